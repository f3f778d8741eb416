#include "core/world.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>
#include <omp.h>

namespace regolith::core {

namespace {

// Below this many items a loop runs serially: a thread team costs more than it saves.
constexpr std::size_t kSerialBelow = 512;

std::uint64_t pairKey(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}
std::uint64_t wallKey(std::uint32_t pid, std::size_t w) {
  return (static_cast<std::uint64_t>(pid) << 32) | static_cast<std::uint32_t>(w);
}

// Looks a key up in a key-sorted history; returns null when the contact had none.
const HistoryEntry* findHistory(const std::vector<HistoryEntry>& h, std::uint64_t key) {
  auto it = std::lower_bound(h.begin(), h.end(), key,
                             [](const HistoryEntry& e, std::uint64_t k) { return e.key < k; });
  return it != h.end() && it->key == key ? &*it : nullptr;
}

// Closest point of segment [a, b] to c.
Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

}  // namespace

double stableTimeStep(double min_mass, double kn, double fraction, bool force) {
  if (!(fraction > 0.0)) throw std::invalid_argument("time step fraction must be positive");
  if (fraction > 0.3 && !force)
    throw std::invalid_argument(fmt::format(
        "time step fraction {} exceeds the guard 0.3 (dashpots with xi = 0.4 cut the stability "
        "limit to about 0.68 of the undamped one); force it explicitly to run anyway",
        fraction));
  return fraction * std::sqrt(min_mass / kn);
}

World::World(const Material& material, const Environment& environment)
    : material_(material), environment_(environment), disk_law_(diskLaw(material, environment)) {
  threads_ = omp_get_max_threads();
}

void World::setModel(const Material& material, const Environment& environment) {
  material_ = material;
  environment_ = environment;
  disk_law_ = diskLaw(material, environment);
  updateWallLaws();
  updatePairConstants();  // the common radius may have changed
  forces_valid_ = false;
}

void World::updateWallLaws() {
  wall_laws_.clear();
  for (const auto& w : walls_) wall_laws_.push_back(wallLaw(material_, environment_, w.surface));
}

std::size_t World::addWall(const Wall& wall, WallDriver driver) {
  walls_.push_back(wall);
  drivers_.push_back(std::move(driver));
  wall_active_.push_back(true);
  wall_travel_.push_back(0.0);
  updateWallLaws();
  lists_valid_ = false;
  forces_valid_ = false;
  return walls_.size() - 1;
}

std::size_t World::wallIndex(const std::string& name) const {
  for (std::size_t w = 0; w < walls_.size(); ++w)
    if (walls_[w].name == name) return w;
  throw std::out_of_range(fmt::format("no wall named '{}'", name));
}

void World::setWallDriver(std::size_t w, WallDriver driver) { drivers_.at(w) = std::move(driver); }

void World::setWallSurface(std::size_t w, const WallSurface& surface) {
  walls_.at(w).surface = surface;
  updateWallLaws();
}

bool World::wallActive(std::size_t w) const { return wall_active_.at(w); }

void World::removeWall(std::size_t w) {
  wall_active_.at(w) = false;
  walls_[w].force = Vec2::Zero();
  walls_[w].moment_origin = 0.0;
  walls_[w].contacts = 0;
  lists_valid_ = false;
}

void World::setTimeStep(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("time step must be positive");
  dt_ = dt;
}

void World::setThreads(int threads) { threads_ = std::max(1, threads); }

void World::setSkin(double skin) {
  if (!(skin > 0.0)) throw std::invalid_argument("Verlet skin must be positive");
  skin_ = skin;
  lists_valid_ = false;
}

void World::addObserver(std::int64_t interval, Observer observer) {
  if (interval <= 0) throw std::invalid_argument("observer interval must be positive");
  observers_.emplace_back(interval, std::move(observer));
}

void World::prepare() {
  rebuild(sort_interval_ > 0);
  computeForces(0.0, 0.0);
}

void World::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step();
}

void World::driveWalls(double t_mid) {
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    if (!drivers_[w]) continue;
    Wall& wall = walls_[w];
    wall.velocity = drivers_[w](*this, w, t_mid);
    const Vec2 d = wall.velocity * dt_;
    wall.a += d;
    wall.b += d;
    wall_travel_[w] += d.norm();
  }
}

void World::step() {
  if (!forces_valid_) {
    if (!lists_valid_) rebuild(sort_interval_ > 0);
    computeForces(0.0, 0.0);
  }
  const double dt = dt_, half = 0.5 * dt_;
  driveWalls(time_ + half);

  // First half-kick and drift; the largest displacement since the last list build.
  const std::size_t n = p_.size();
  const bool have_ref = x_ref_.size() == n;
  const int team = n > kSerialBelow ? threads_ : 1;
  drift_split_.prepare(team, n);
  thread_max_d2_.assign(static_cast<std::size_t>(team), 0.0);
#pragma omp parallel num_threads(team)
  for (int part = omp_get_thread_num(); part < team; part += omp_get_num_threads()) {
    const double start = omp_get_wtime();
    const auto [lo, hi] = drift_split_.range(part);
    double max_d2 = 0.0;
    for (std::size_t i = lo; i < hi; ++i) {
      p_.vx[i] += half * p_.fx[i] * p_.inv_m[i];
      p_.vy[i] += half * p_.fy[i] * p_.inv_m[i];
      p_.w[i] += half * p_.tq[i] * p_.inv_i[i];
      p_.x[i] += dt * p_.vx[i];
      p_.y[i] += dt * p_.vy[i];
      p_.theta[i] += dt * p_.w[i];
      if (have_ref) {
        const double dx = p_.x[i] - x_ref_[i], dy = p_.y[i] - y_ref_[i];
        max_d2 = std::max(max_d2, dx * dx + dy * dy);
      }
    }
    thread_max_d2_[static_cast<std::size_t>(part)] = max_d2;
    drift_split_.record(part, omp_get_wtime() - start);
  }
  drift_split_.rebalance();
  // A maximum is exact in any order: the split does not reach the bits.
  const double max_d2 = *std::max_element(thread_max_d2_.begin(), thread_max_d2_.end());
  max_disp_ = std::sqrt(max_d2);

  // Neighbour update: a pair gap closes by at most twice the largest disk displacement, a
  // wall gap by that displacement plus the wall's travel.
  const double wall_travel =
      wall_travel_.empty() ? 0.0 : *std::max_element(wall_travel_.begin(), wall_travel_.end());
  const bool resort = sort_interval_ > 0 && step_ % sort_interval_ == 0 && step_ > 0;
  if (resort || !lists_valid_ || !have_ref || 2.0 * max_disp_ >= skin_ ||
      max_disp_ + wall_travel >= skin_)
    rebuild(resort);

  computeForces(dt, half);  // with the second half-kick fused into the gather

  ++step_;
  time_ += dt;
  for (auto& [interval, observer] : observers_)
    if (step_ % interval == 0) observer(*this);
}

void World::rebuild(bool resort) {
  // History by id, so it survives re-sorting and the new layout.
  std::vector<HistoryEntry> ph, wh;
  if (pending_history_) {
    ph.swap(pending_pair_history_);
    wh.swap(pending_wall_history_);
    pending_history_ = false;
  } else {
    ph = pairHistory();
    wh = wallHistory();
  }

  if (resort) p_.permute(spatialOrder(p_, 2.0 * p_.maxRadius() + skin_));

  const std::size_t n = p_.size();
  pairs_ = buildPairList(p_, skin_, threads_);
  const std::size_t ns = pairs_.size();
  h_fs_.assign(ns, 0.0);
  h_mr_.assign(ns, 0.0);
  s_out_.assign(ns, SlotForces{});
  s_touch_.assign(ns, 0);
  updatePairConstants();
  if (!ph.empty()) {
#pragma omp parallel for schedule(static) num_threads(threads_) if (n > kSerialBelow)
    for (std::size_t s = 0; s < ns; ++s) {
      const std::uint32_t id_i = p_.id[pairs_.first[s]], id_j = p_.id[pairs_.second[s]];
      if (const auto* e = findHistory(ph, pairKey(id_i, id_j))) {
        h_fs_[s] = e->fs;
        h_mr_[s] = id_i < id_j ? e->mr : -e->mr;
      }
    }
  }

  // Slots where each disk is the second body, in ascending order of the first.
  tr_start_.assign(n + 1, 0);
  for (std::size_t s = 0; s < ns; ++s) ++tr_start_[pairs_.second[s] + 1];
  std::partial_sum(tr_start_.begin(), tr_start_.end(), tr_start_.begin());
  tr_slot_.resize(ns);
  {
    std::vector<std::uint32_t> fill(tr_start_.begin(), tr_start_.end() - 1);
    for (std::size_t s = 0; s < ns; ++s) tr_slot_[fill[pairs_.second[s]]++] = static_cast<std::uint32_t>(s);
  }

  // Wall candidates, disk by disk.
  w_particle_.clear();
  w_wall_.clear();
  w_row_start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 c(p_.x[i], p_.y[i]);
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      if (!wall_active_[w]) continue;
      const Vec2 q = closestOnSegment(walls_[w].a, walls_[w].b, c);
      const double cut = p_.r[i] + skin_;
      if ((q - c).squaredNorm() < cut * cut) {
        w_particle_.push_back(static_cast<std::uint32_t>(i));
        w_wall_.push_back(static_cast<std::uint32_t>(w));
      }
    }
    w_row_start_[i + 1] = static_cast<std::uint32_t>(w_particle_.size());
  }
  const std::size_t nw = w_particle_.size();
  wh_fs_.assign(nw, 0.0);
  wh_mr_.assign(nw, 0.0);
  for (auto* v : {&ws_fx_, &ws_fy_, &ws_tq_, &ws_mr_, &ws_cx_, &ws_cy_}) v->assign(nw, 0.0);
  ws_touch_.assign(nw, 0);
  for (std::size_t s = 0; s < nw && !wh.empty(); ++s) {
    if (const auto* e = findHistory(wh, wallKey(p_.id[w_particle_[s]], w_wall_[s]))) {
      wh_fs_[s] = e->fs;
      wh_mr_[s] = e->mr;
    }
  }

  x_ref_ = p_.x;
  y_ref_ = p_.y;
  std::fill(wall_travel_.begin(), wall_travel_.end(), 0.0);
  max_disp_ = 0.0;
  lists_valid_ = true;
  ++rebuilds_;
}

void World::updatePairConstants() {
  const std::size_t ns = pairs_.size();
  s_const_.resize(ns);
#pragma omp parallel for schedule(static) num_threads(threads_) if (p_.size() > kSerialBelow)
  for (std::size_t s = 0; s < ns; ++s) {
    const std::uint32_t i = pairs_.first[s], j = pairs_.second[s];
    s_const_.set(s, contactConstants(disk_law_, disk_law_.commonRadius(p_.r[i], p_.r[j]),
                                     p_.m[i] * p_.m[j] / (p_.m[i] + p_.m[j])));
  }
}

void World::computeForces(double dt_h, double kick) {
  const std::size_t n = p_.size();
  const std::size_t ns = pairs_.size();
  const ContactLaw& law = disk_law_;

  // Disk–disk contacts, each into its own slot, in blocks of slots (pair_forces.hpp).
  const PairSlotsView view{p_.x.data(), p_.y.data(), p_.r.data(), p_.vx.data(), p_.vy.data(),
                           p_.w.data(), pairs_.first.data(), pairs_.second.data(),
                           s_const_.cn.data(), s_const_.cs.data(), s_const_.b.data(),
                           s_const_.kr_kappa.data(), s_const_.cr.data(), h_fs_.data(),
                           h_mr_.data(), s_out_.data(), s_touch_.data()};
  const PairKernel kernel = pair_kernel_;
  const std::size_t nw = w_particle_.size();
  const double gx = gravity_.x(), gy = gravity_.y();
  const int team = n > kSerialBelow ? threads_ : 1;
  pair_split_.prepare(team, ns);
  gather_split_.prepare(team, n);
  // One parallel region for the three loops: a fork costs as much as a loop over a small bed's
  // walls. Each slot and each disk does what it did alone, so the bits do not depend on the
  // split. (A team smaller than asked for takes the ranges in turn.)
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num(), got = omp_get_num_threads();
    const double start = omp_get_wtime();
    for (int part = t; part < team; part += got) {
      const auto [lo, hi] = pair_split_.range(part);
      pairForces(kernel, law, view, dt_h, lo, hi);
    }

    // Disk–wall contacts: the disk is body i, the wall body j. Independent of the pair slots.
    // The pair split is timed with them, so that the threads reach the barrier the gather
    // needs together.
#pragma omp for schedule(static) nowait
    for (std::size_t s = 0; s < nw; ++s) {
      const std::uint32_t i = w_particle_[s];
      const Wall& wall = walls_[w_wall_[s]];
      const Vec2 c(p_.x[i], p_.y[i]);
      const Vec2 q = closestOnSegment(wall.a, wall.b, c);
      const Vec2 dq = q - c;
      const double d2 = dq.squaredNorm();
      if (d2 >= p_.r[i] * p_.r[i] || d2 == 0.0) {
        wh_fs_[s] = wh_mr_[s] = 0.0;
        ws_fx_[s] = ws_fy_[s] = ws_tq_[s] = ws_mr_[s] = 0.0;
        ws_touch_[s] = 0;
        continue;
      }
      const double d = std::sqrt(d2);
      const double nx = dq.x() / d, ny = dq.y() / d;
      const double tx = -ny, ty = nx;
      const double dvx = wall.velocity.x() - p_.vx[i], dvy = wall.velocity.y() - p_.vy[i];
      ContactKinematics k;
      k.overlap = p_.r[i] - d;
      k.rbar = p_.r[i];
      k.m_eff = p_.m[i];
      k.vn = dvx * nx + dvy * ny;
      const ContactLaw& wlaw = wall_laws_[w_wall_[s]];
      const double arm = wlaw.leverArm(p_.r[i], k.overlap);
      k.vt = dvx * tx + dvy * ty - p_.w[i] * arm;
      k.dw = p_.w[i];
      ContactHistory h{wh_fs_[s], wh_mr_[s]};
      const ContactForces f = evaluate(wlaw, k, h, dt_h);
      wh_fs_[s] = h.fs;
      wh_mr_[s] = h.mr;
      ws_fx_[s] = -(f.fn * nx + f.fs * tx);
      ws_fy_[s] = -(f.fn * ny + f.fs * ty);
      ws_tq_[s] = -wlaw.torqueArm(p_.r[i], k.overlap) * f.fs - f.mr;
      ws_mr_[s] = f.mr;
      ws_cx_[s] = q.x();
      ws_cy_[s] = q.y();
      ws_touch_[s] = 1;
    }
    if (got == team) pair_split_.record(t, omp_get_wtime() - start);
#pragma omp barrier

    // Gather: gravity, then slots as second body, as first body, then walls — a fixed order;
    // then the kick v += kick F/m (the step's second half-kick; 0 when only reading forces).
    for (int part = t; part < team; part += got) {
      const double gather_start = omp_get_wtime();
      const auto [lo, hi] = gather_split_.range(part);
      for (std::size_t i = lo; i < hi; ++i) {
        double fx = p_.m[i] * gx, fy = p_.m[i] * gy, tq = 0.0;
        for (std::uint32_t k = tr_start_[i]; k < tr_start_[i + 1]; ++k) {
          const SlotForces& o = s_out_[tr_slot_[k]];
          fx += o.fx;
          fy += o.fy;
          tq += o.tj;
        }
        for (std::uint32_t s = pairs_.row_start[i]; s < pairs_.row_start[i + 1]; ++s) {
          const SlotForces& o = s_out_[s];
          fx -= o.fx;
          fy -= o.fy;
          tq += o.ti;
        }
        for (std::uint32_t s = w_row_start_[i]; s < w_row_start_[i + 1]; ++s) {
          fx += ws_fx_[s];
          fy += ws_fy_[s];
          tq += ws_tq_[s];
        }
        p_.fx[i] = fx;
        p_.fy[i] = fy;
        p_.tq[i] = tq;
        if (kick != 0.0) {
          p_.vx[i] += kick * fx * p_.inv_m[i];
          p_.vy[i] += kick * fy * p_.inv_m[i];
          p_.w[i] += kick * tq * p_.inv_i[i];
        }
      }
      gather_split_.record(part, omp_get_wtime() - gather_start);
    }
  }  // omp parallel
  pair_split_.rebalance();
  gather_split_.rebalance();

  // Wall totals in slot order.
  for (auto& w : walls_) {
    w.force = Vec2::Zero();
    w.moment_origin = 0.0;
    w.contacts = 0;
  }
  for (std::size_t s = 0; s < nw; ++s) {
    if (!ws_touch_[s]) continue;
    Wall& w = walls_[w_wall_[s]];
    const Vec2 f(-ws_fx_[s], -ws_fy_[s]);
    w.force += f;
    w.moment_origin += cross(Vec2(ws_cx_[s], ws_cy_[s]), f) + ws_mr_[s];
    ++w.contacts;
  }
  forces_valid_ = true;
}

EnergyBreakdown World::energy() const {
  EnergyBreakdown e;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e.kinetic_translation += 0.5 * p_.m[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]);
    e.kinetic_rotation += 0.25 * p_.m[i] * p_.r[i] * p_.r[i] * p_.w[i] * p_.w[i];
    e.gravity_potential -= p_.m[i] * (gravity_.x() * p_.x[i] + gravity_.y() * p_.y[i]);
  }
  const auto add_springs = [&](const ContactLaw& law, double overlap, double rbar, double fs,
                               double mr) {
    e.normal_spring += 0.5 * law.kn * overlap * overlap;
    e.tangential_spring += 0.5 * fs * fs / law.ks;
    if (law.rolling) e.rolling_spring += 0.5 * mr * mr / law.rollingStiffness(rbar);
  };
  for (std::size_t s = 0; s < pairs_.size(); ++s) {
    if (!s_touch_[s]) continue;
    const std::uint32_t i = pairs_.first[s], j = pairs_.second[s];
    const double d = std::hypot(p_.x[j] - p_.x[i], p_.y[j] - p_.y[i]);
    add_springs(disk_law_, p_.r[i] + p_.r[j] - d, disk_law_.commonRadius(p_.r[i], p_.r[j]), h_fs_[s],
                h_mr_[s]);
  }
  for (std::size_t s = 0; s < w_particle_.size(); ++s) {
    if (!ws_touch_[s]) continue;
    const std::uint32_t i = w_particle_[s];
    const double d = std::hypot(ws_cx_[s] - p_.x[i], ws_cy_[s] - p_.y[i]);
    add_springs(wall_laws_[w_wall_[s]], p_.r[i] - d, p_.r[i], wh_fs_[s], wh_mr_[s]);
  }
  return e;
}

std::vector<ContactRecord> World::contacts() const {
  std::vector<ContactRecord> out;
  for (std::size_t s = 0; s < pairs_.size(); ++s) {
    if (!s_touch_[s]) continue;
    const std::uint32_t i = pairs_.first[s], j = pairs_.second[s];
    const Vec2 xi(p_.x[i], p_.y[i]), xj(p_.x[j], p_.y[j]);
    const double d = (xj - xi).norm();
    const Vec2 nrm = (xj - xi) / d;
    out.push_back({i, j, false, xi + (p_.r[i] - 0.5 * (p_.r[i] + p_.r[j] - d)) * nrm, nrm,
                   Vec2(s_out_[s].fx, s_out_[s].fy), p_.r[i] + p_.r[j] - d});
  }
  for (std::size_t s = 0; s < w_particle_.size(); ++s) {
    if (!ws_touch_[s]) continue;
    const std::uint32_t i = w_particle_[s];
    const Vec2 c(ws_cx_[s], ws_cy_[s]), xi(p_.x[i], p_.y[i]);
    const double d = (c - xi).norm();
    out.push_back({i, w_wall_[s], true, c, (c - xi) / d, Vec2(-ws_fx_[s], -ws_fy_[s]), p_.r[i] - d});
  }
  return out;
}

std::size_t World::touchingPairs() const {
  return static_cast<std::size_t>(std::count(s_touch_.begin(), s_touch_.end(), 1));
}

std::vector<int> World::contactsPerParticle() const {
  std::vector<int> c(p_.size(), 0);
  for (std::size_t s = 0; s < pairs_.size(); ++s)
    if (s_touch_[s]) {
      ++c[pairs_.first[s]];
      ++c[pairs_.second[s]];
    }
  for (std::size_t s = 0; s < w_particle_.size(); ++s)
    if (ws_touch_[s]) ++c[w_particle_[s]];
  return c;
}

double World::maxUnbalancedForceRatio() const {
  // Mean unbalanced force over mean contact force (docs/procedures.md §2's equilibrium measure).
  double unbalanced = 0.0, contact = 0.0;
  std::size_t nc = 0, nf = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.inv_m[i] == 0.0) continue;
    unbalanced += std::hypot(p_.fx[i], p_.fy[i]);
    ++nf;
  }
  for (std::size_t s = 0; s < pairs_.size(); ++s)
    if (s_touch_[s]) {
      contact += std::hypot(s_out_[s].fx, s_out_[s].fy);
      ++nc;
    }
  for (std::size_t s = 0; s < w_particle_.size(); ++s)
    if (ws_touch_[s]) {
      contact += std::hypot(ws_fx_[s], ws_fy_[s]);
      ++nc;
    }
  if (nf == 0 || nc == 0 || contact == 0.0) return 0.0;
  return (unbalanced / nf) / (contact / nc);
}

double World::maxOverlapRatio() const {
  double worst = 0.0;
  for (std::size_t s = 0; s < pairs_.size(); ++s) {
    if (!s_touch_[s]) continue;
    const std::uint32_t i = pairs_.first[s], j = pairs_.second[s];
    const double d = std::hypot(p_.x[j] - p_.x[i], p_.y[j] - p_.y[i]);
    worst = std::max(worst, (p_.r[i] + p_.r[j] - d) / std::min(p_.r[i], p_.r[j]));
  }
  for (std::size_t s = 0; s < w_particle_.size(); ++s) {
    if (!ws_touch_[s]) continue;
    const std::uint32_t i = w_particle_[s];
    worst = std::max(worst, (p_.r[i] - std::hypot(ws_cx_[s] - p_.x[i], ws_cy_[s] - p_.y[i])) / p_.r[i]);
  }
  return worst;
}

void World::checkStability(double max_overlap_ratio) const {
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (!std::isfinite(p_.x[i]) || !std::isfinite(p_.y[i]) || !std::isfinite(p_.vx[i]) || !std::isfinite(p_.vy[i]) ||
        !std::isfinite(p_.w[i]))
      throw std::runtime_error(fmt::format("unstable integration at step {}: disk {} has a non-finite state",
                                           step_, p_.id[i]));
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.x[i] < domain_lo_.x() || p_.x[i] > domain_hi_.x() || p_.y[i] < domain_lo_.y() || p_.y[i] > domain_hi_.y())
      throw std::runtime_error(fmt::format(
          "unstable integration at step {}: disk {} left the domain, at ({:.4g}, {:.4g}) m; reduce "
          "time.step_fraction or the loading rate",
          step_, p_.id[i], p_.x[i], p_.y[i]));
  const double worst = maxOverlapRatio();
  if (worst > max_overlap_ratio)
    throw std::runtime_error(fmt::format(
        "unstable integration at step {}: an overlap reached {:.0f} % of a radius (limit {:.0f} %); "
        "reduce time.step_fraction or the loading rate",
        step_, 100 * worst, 100 * max_overlap_ratio));
}

std::vector<HistoryEntry> World::pairHistory() const {
  std::vector<HistoryEntry> h;
  for (std::size_t s = 0; s < pairs_.size(); ++s) {
    if (h_fs_[s] == 0.0 && h_mr_[s] == 0.0) continue;
    const std::uint32_t id_i = p_.id[pairs_.first[s]], id_j = p_.id[pairs_.second[s]];
    // fs is the same seen from either disk; mr is stored as the moment on the higher id.
    h.push_back({pairKey(id_i, id_j), h_fs_[s], id_i < id_j ? h_mr_[s] : -h_mr_[s]});
  }
  std::sort(h.begin(), h.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  return h;
}

std::vector<HistoryEntry> World::wallHistory() const {
  std::vector<HistoryEntry> h;
  for (std::size_t s = 0; s < w_particle_.size(); ++s)
    if (wh_fs_[s] != 0.0 || wh_mr_[s] != 0.0)
      h.push_back({wallKey(p_.id[w_particle_[s]], w_wall_[s]), wh_fs_[s], wh_mr_[s]});
  std::sort(h.begin(), h.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  return h;
}

void World::restore(Particles p, double time, std::int64_t step,
                    std::vector<HistoryEntry> pair_history, std::vector<HistoryEntry> wall_history) {
  p_ = std::move(p);
  time_ = time;
  step_ = step;
  std::sort(pair_history.begin(), pair_history.end(), [](auto& a, auto& b) { return a.key < b.key; });
  std::sort(wall_history.begin(), wall_history.end(), [](auto& a, auto& b) { return a.key < b.key; });
  pending_pair_history_ = std::move(pair_history);
  pending_wall_history_ = std::move(wall_history);
  pending_history_ = true;
  // Lists are rebuilt (without re-sorting) at the next step; the forces are the saved ones.
  rebuild(false);
  forces_valid_ = true;
}

}  // namespace regolith::core
