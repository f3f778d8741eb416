// The disk–disk slot kernel, scalar and SIMD (see pair_forces.hpp for why they agree to the
// bit). Highway compiles this file once per instruction set (foreach_target.h) and picks the
// best one the machine runs at the first call.
#include "core/pair_forces.hpp"

#include <algorithm>
#include <stdexcept>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/pair_forces.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace regolith::core {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// pairForcesScalar's slot loop, N slots per instruction. Every line names the scalar
// expression it mirrors; the operands are taken in the same order, so each lane rounds alike.
void PairForcesLanes(const ContactLaw& law, const PairSlotsView& v, double dt, std::size_t begin,
                     std::size_t end) {
  const hn::ScalableTag<double> d;
  const hn::RebindToUnsigned<decltype(d)> du64;
  const hn::RebindToSigned<decltype(d)> di64;
  const hn::Rebind<std::uint32_t, decltype(d)> du32;
  const std::size_t lanes = hn::Lanes(d);
  using V = hn::Vec<decltype(d)>;

  const V kn = hn::Set(d, law.kn), ks = hn::Set(d, law.ks), mu = hn::Set(d, law.mu);
  const V vdw_pressure = hn::Set(d, law.vdw_pressure), lever_shift = hn::Set(d, law.lever_shift);
  const V kappa = hn::Set(d, law.kappa), six = hn::Set(d, 6.0), step = hn::Set(d, dt);
  const V one = hn::Set(d, 1.0);
  HWY_ALIGN double touched[hn::MaxLanes(d)];

  std::size_t s = begin;
  for (; s + lanes <= end; s += lanes) {
    const auto i = hn::BitCast(di64, hn::PromoteTo(du64, hn::LoadU(du32, v.first + s)));
    const auto j = hn::BitCast(di64, hn::PromoteTo(du64, hn::LoadU(du32, v.second + s)));
    const V xi = hn::GatherIndex(d, v.x, i), xj = hn::GatherIndex(d, v.x, j);
    const V yi = hn::GatherIndex(d, v.y, i), yj = hn::GatherIndex(d, v.y, j);
    const V ri = hn::GatherIndex(d, v.r, i), rj = hn::GatherIndex(d, v.r, j);

    const V dx = hn::Sub(xj, xi), dy = hn::Sub(yj, yi);      // x[j] - x[i], y[j] - y[i]
    const V rsum = hn::Add(ri, rj);                           // r[i] + r[j]
    const V d2 = hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy));   // dx * dx + dy * dy
    const auto touching = hn::Not(hn::Ge(d2, hn::Mul(rsum, rsum)));  // !(d2 >= rsum * rsum)

    V fx = hn::Zero(d), fy = fx, ti = fx, tj = fx, fs_new = fx, mr_new = fx;
    if (!hn::AllFalse(d, touching)) {
      const V vxi = hn::GatherIndex(d, v.vx, i), vxj = hn::GatherIndex(d, v.vx, j);
      const V vyi = hn::GatherIndex(d, v.vy, i), vyj = hn::GatherIndex(d, v.vy, j);
      const V wi = hn::GatherIndex(d, v.w, i), wj = hn::GatherIndex(d, v.w, j);

      const V dist = hn::Sqrt(d2);
      const V nx = hn::Div(dx, dist), ny = hn::Div(dy, dist);
      const V tx = hn::Neg(ny), ty = nx;
      const V dvx = hn::Sub(vxj, vxi), dvy = hn::Sub(vyj, vyi);
      const V overlap = hn::Sub(rsum, dist);
      const V vn = hn::Add(hn::Mul(dvx, nx), hn::Mul(dvy, ny));
      const V arm_i = hn::Sub(ri, hn::Mul(lever_shift, overlap));  // r - lever_shift * overlap
      const V arm_j = hn::Sub(rj, hn::Mul(lever_shift, overlap));
      // dvx * tx + dvy * ty - (w[i] * arm_i + w[j] * arm_j)
      const V vt = hn::Sub(hn::Add(hn::Mul(dvx, tx), hn::Mul(dvy, ty)),
                           hn::Add(hn::Mul(wi, arm_i), hn::Mul(wj, arm_j)));
      const V dw = hn::Sub(wi, wj);

      // evaluate(): normal
      const V cn = hn::LoadU(d, v.cn + s), cs = hn::LoadU(d, v.cs + s), b = hn::LoadU(d, v.b + s);
      const V f_elastic = hn::Mul(kn, overlap);
      const V f_vdw = hn::Mul(vdw_pressure, b);
      V fn = hn::Sub(hn::Sub(f_elastic, f_vdw), hn::Mul(cn, vn));  // f_elastic - f_vdw - cn vn
      if (law.clamp) {
        const V pull = hn::Neg(f_vdw);
        fn = hn::IfThenElse(hn::Lt(fn, pull), pull, fn);  // if (fn < -f_vdw) fn = -f_vdw
      }
      // tangential: fs = h.fs - ks * vt * dt, capped at mu f_elastic; no dashpot while sliding
      V fs = hn::Sub(hn::LoadU(d, v.h_fs + s), hn::Mul(hn::Mul(ks, vt), step));
      const V fs_max = hn::Mul(mu, f_elastic);
      const auto sliding = hn::Gt(hn::Abs(fs), fs_max);
      fs = hn::IfThenElse(sliding, hn::CopySign(fs_max, fs), fs);
      const V fs_total = hn::IfThenElse(sliding, fs, hn::Sub(fs, hn::Mul(cs, vt)));
      fs_new = fs;
      // rolling: mr = h.mr + kr_kappa * dw * dt, capped at f_elastic b / 6
      V mr_total = hn::Zero(d);
      mr_new = hn::LoadU(d, v.h_mr + s);  // kept as it is when the law has no rolling
      if (law.rolling) {
        V mr = hn::Add(mr_new, hn::Mul(hn::Mul(hn::LoadU(d, v.kr_kappa + s), dw), step));
        const V mr_max = hn::Div(hn::Mul(f_elastic, b), six);
        const auto plastic = hn::Gt(hn::Abs(mr), mr_max);
        mr = hn::IfThenElse(plastic, hn::CopySign(mr_max, mr), mr);
        mr_new = mr;
        mr_total = mr;
        if (law.xi_r > 0.0) {  // mr_total += cr * kappa * dw unless plastic
          const V damped = hn::Add(mr, hn::Mul(hn::Mul(hn::LoadU(d, v.cr + s), kappa), dw));
          mr_total = hn::IfThenElse(plastic, mr, damped);
        }
      }
      // the slot: {fn nx + fs tx, fn ny + fs ty, -arm_i fs - mr, -arm_j fs + mr}
      fx = hn::IfThenElseZero(touching, hn::Add(hn::Mul(fn, nx), hn::Mul(fs_total, tx)));
      fy = hn::IfThenElseZero(touching, hn::Add(hn::Mul(fn, ny), hn::Mul(fs_total, ty)));
      ti = hn::IfThenElseZero(touching, hn::Sub(hn::Mul(hn::Neg(arm_i), fs_total), mr_total));
      tj = hn::IfThenElseZero(touching, hn::Add(hn::Mul(hn::Neg(arm_j), fs_total), mr_total));
      fs_new = hn::IfThenElseZero(touching, fs_new);
      mr_new = hn::IfThenElseZero(touching, mr_new);
    }
    hn::StoreU(fs_new, d, v.h_fs + s);
    hn::StoreU(mr_new, d, v.h_mr + s);
    hn::StoreInterleaved4(fx, fy, ti, tj, d, reinterpret_cast<double*>(v.out + s));
    hn::Store(hn::IfThenElseZero(touching, one), d, touched);
    for (std::size_t k = 0; k < lanes; ++k) v.touch[s + k] = touched[k] != 0.0 ? 1 : 0;
  }
  pairForcesScalar(law, v, dt, s, end);  // the last slots, fewer than a vector
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }
std::size_t LaneCount() { return hn::Lanes(hn::ScalableTag<double>()); }

}  // namespace HWY_NAMESPACE
}  // namespace regolith::core
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace regolith::core {

static_assert(sizeof(SlotForces) == 4 * sizeof(double), "StoreInterleaved4 writes slots as 4 doubles");

HWY_EXPORT(PairForcesLanes);
HWY_EXPORT(TargetName);
HWY_EXPORT(LaneCount);

void PairConstants::resize(std::size_t n) {
  for (auto* field : {&cn, &cs, &b, &kr_kappa, &cr}) field->resize(n);
}

PairKernel pairKernelByName(std::string_view name) {
  if (name == "scalar") return PairKernel::Scalar;
  if (name == "simd") return PairKernel::Simd;
  throw std::invalid_argument("unknown pair kernel '" + std::string(name) + "' (scalar | simd)");
}

std::string_view name(PairKernel k) { return k == PairKernel::Simd ? "simd" : "scalar"; }

void pairForcesScalar(const ContactLaw& law, const PairSlotsView& v, double dt, std::size_t begin,
                      std::size_t end) {
  for (std::size_t s = begin; s < end; ++s) {
    const std::uint32_t i = v.first[s], j = v.second[s];
    const double dx = v.x[j] - v.x[i], dy = v.y[j] - v.y[i];
    const double rsum = v.r[i] + v.r[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rsum * rsum) {
      // No contact: no force of any kind, and the history is gone.
      v.h_fs[s] = 0.0;
      v.h_mr[s] = 0.0;
      v.out[s] = SlotForces{};
      v.touch[s] = 0;
      continue;
    }
    const double d = std::sqrt(d2);
    const double nx = dx / d, ny = dy / d;
    const double tx = -ny, ty = nx;
    const double dvx = v.vx[j] - v.vx[i], dvy = v.vy[j] - v.vy[i];
    ContactKinematics k{};  // rbar and m_eff are in the slot's constants
    k.overlap = rsum - d;
    k.vn = dvx * nx + dvy * ny;
    const double arm_i = law.leverArm(v.r[i], k.overlap), arm_j = law.leverArm(v.r[j], k.overlap);
    k.vt = dvx * tx + dvy * ty - (v.w[i] * arm_i + v.w[j] * arm_j);
    k.dw = v.w[i] - v.w[j];
    ContactHistory h{v.h_fs[s], v.h_mr[s]};
    const ContactConstants c{v.cn[s], v.cs[s], v.b[s], v.kr_kappa[s], v.cr[s]};
    const ContactForces f = evaluate(law, k, c, h, dt);
    v.h_fs[s] = h.fs;
    v.h_mr[s] = h.mr;
    const double tarm_i = law.torqueArm(v.r[i], k.overlap), tarm_j = law.torqueArm(v.r[j], k.overlap);
    v.out[s] = {f.fn * nx + f.fs * tx, f.fn * ny + f.fs * ty, -tarm_i * f.fs - f.mr, -tarm_j * f.fs + f.mr};
    v.touch[s] = 1;
  }
}

void pairForcesSimd(const ContactLaw& law, const PairSlotsView& v, double dt, std::size_t begin,
                    std::size_t end) {
  HWY_DYNAMIC_DISPATCH(PairForcesLanes)(law, v, dt, begin, end);
}

std::string simdTarget() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }
std::size_t simdLanes() { return HWY_DYNAMIC_DISPATCH(LaneCount)(); }

std::vector<std::string> simdTargetsAvailable() {
  std::vector<std::string> names;
  for (const std::int64_t t : hwy::SupportedAndGeneratedTargets()) names.emplace_back(hwy::TargetName(t));
  return names;
}

void withSimdTarget(const std::string& target, void (*body)(void*), void* context) {
  std::int64_t bit = 0;
  for (const std::int64_t t : hwy::SupportedAndGeneratedTargets())
    if (target == hwy::TargetName(t)) bit = t;
  if (bit == 0) throw std::invalid_argument("no SIMD path for target '" + target + "' on this machine");
  hwy::SetSupportedTargetsForTest(bit);
  hwy::GetChosenTarget().Update(hwy::SupportedTargets());
  try {
    body(context);
  } catch (...) {
    hwy::SetSupportedTargetsForTest(0);
    hwy::GetChosenTarget().Update(hwy::SupportedTargets());
    throw;
  }
  hwy::SetSupportedTargetsForTest(0);
  hwy::GetChosenTarget().Update(hwy::SupportedTargets());
}

}  // namespace regolith::core
#endif  // HWY_ONCE
