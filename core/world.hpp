#pragma once
// The DEM engine: disks, walls, the contact law and the time step.
//
// One step (velocity Verlet), in this order:
//   1. kinematic walls: each driven wall gets its velocity for t + dt/2 and moves by v dt
//   2. first half-kick and drift of the disks (v += F/m dt/2, x += v dt; same for rotation)
//   3. neighbour update: re-sort on schedule, rebuild when the skin may have been used up
//   4. body forces (gravity) and contact forces: each contact is computed once into its own
//      slot, then each disk gathers its slots in a fixed order (bit-identical for any thread
//      count); wall totals are summed over wall slots in slot order
//   5. second half-kick
//   6. observers whose interval divides the step count
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/balanced_split.hpp"
#include "core/contact_law.hpp"
#include "core/neighbor.hpp"
#include "core/pair_forces.hpp"
#include "core/particles.hpp"
#include "core/wall.hpp"

namespace regolith::core {

class World;

// Sets a wall's velocity for the step about to be taken (t_mid = t + dt/2): prescribed
// kinematics ignore the world; a servo reads wall forces from it.
using WallDriver = std::function<Vec2(const World& world, std::size_t wall, double t_mid)>;
using Observer = std::function<void(const World& world)>;

// A contact's history in id terms, independent of particle order: key = (lo id << 32 | hi id)
// for a pair, with mr the moment on the higher id (fs reads the same from either disk);
// (particle id << 32 | wall index) for a wall contact.
struct HistoryEntry {
  std::uint64_t key;
  double fs, mr;
};

struct EnergyBreakdown {
  double kinetic_translation = 0, kinetic_rotation = 0, gravity_potential = 0;
  double normal_spring = 0, tangential_spring = 0, rolling_spring = 0;
  double kinetic() const { return kinetic_translation + kinetic_rotation; }
  double total() const {
    return kinetic() + gravity_potential + normal_spring + tangential_spring + rolling_spring;
  }
};

// One touching contact, as the stress and fabric measurements need it.
struct ContactRecord {
  std::uint32_t i, j;  // particle indices; j is a wall index when wall is true
  bool wall;
  Vec2 point;          // contact point (on the wall for wall contacts)
  Vec2 normal;         // from i to j
  Vec2 force_on_j;     // force on j (a wall's reaction for wall contacts)
  double overlap;
};

class World {
 public:
  World(const Material& material, const Environment& environment);

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }

  // The contact model; changing it keeps every contact's history.
  void setModel(const Material& material, const Environment& environment);
  const Material& material() const { return material_; }
  const Environment& environment() const { return environment_; }
  const ContactLaw& diskContactLaw() const { return disk_law_; }

  std::size_t addWall(const Wall& wall, WallDriver driver = nullptr);
  std::size_t numWalls() const { return walls_.size(); }
  Wall& wall(std::size_t w) { return walls_[w]; }
  const Wall& wall(std::size_t w) const { return walls_[w]; }
  std::size_t wallIndex(const std::string& name) const;  // throws if absent
  void setWallDriver(std::size_t w, WallDriver driver);
  void setWallSurface(std::size_t w, const WallSurface& surface);
  // Takes a wall out of the simulation (a slump test's gate): its contacts end.
  void removeWall(std::size_t w);
  bool wallActive(std::size_t w) const;

  void setGravity(const Vec2& g) { gravity_ = g; }
  const Vec2& gravity() const { return gravity_; }
  void setTimeStep(double dt);
  double timeStep() const { return dt_; }
  void setThreads(int threads);
  int threads() const { return threads_; }
  // The disk–disk kernel: SIMD by default; the scalar reference gives the same bits.
  void setPairKernel(PairKernel k) { pair_kernel_ = k; }
  PairKernel pairKernel() const { return pair_kernel_; }
  // Verlet skin (m) and the interval, in steps, of spatial re-sorting (0: never).
  void setSkin(double skin);
  double skin() const { return skin_; }
  void setSortInterval(std::int64_t steps) { sort_interval_ = steps; }

  void addObserver(std::int64_t interval, Observer observer);
  void clearObservers() { observers_.clear(); }

  void run(std::int64_t steps);
  void step();
  // Builds the neighbour lists and evaluates forces without advancing history (done by the
  // first step if not called). Call again after adding or removing disks.
  void prepare();

  double time() const { return time_; }
  std::int64_t stepCount() const { return step_; }
  std::int64_t rebuildCount() const { return rebuilds_; }

  // Diagnostics over the last force evaluation.
  EnergyBreakdown energy() const;
  std::vector<ContactRecord> contacts() const;
  std::size_t touchingPairs() const;
  std::vector<int> contactsPerParticle() const;  // disk–disk plus wall contacts, by index
  double maxUnbalancedForceRatio() const;        // mean |F_net| / mean |contact force|
  // Largest overlap over the smaller radius of its contact (wall contacts included): an
  // explicit integration that has gone unstable shows here first.
  double maxOverlapRatio() const;
  // Throws std::runtime_error when the state is no longer a valid DEM state: non-finite
  // values, overlaps beyond `max_overlap_ratio` of a radius, a disk outside the domain.
  void checkStability(double max_overlap_ratio = 0.25) const;
  // The box no disk may leave (a scenario's bin with a margin); unbounded by default.
  void setDomain(const Vec2& lo, const Vec2& hi) {
    domain_lo_ = lo;
    domain_hi_ = hi;
  }

  // Checkpoint support: history keyed by ids, and a wholesale state restore.
  std::vector<HistoryEntry> pairHistory() const;
  std::vector<HistoryEntry> wallHistory() const;
  // Replaces particles, clock and histories; forces in `p` are taken as evaluated.
  void restore(Particles p, double time, std::int64_t step, std::vector<HistoryEntry> pair_history,
               std::vector<HistoryEntry> wall_history);

 private:
  void driveWalls(double t_mid);
  void rebuild(bool resort);
  void computeForces(double dt_history, double kick);
  void updateWallLaws();
  void updatePairConstants();

  Material material_;
  Environment environment_;
  ContactLaw disk_law_;
  std::vector<ContactLaw> wall_laws_;
  Particles p_;
  std::vector<Wall> walls_;
  std::vector<WallDriver> drivers_;
  std::vector<bool> wall_active_;

  Vec2 gravity_{0.0, -9.8};
  Vec2 domain_lo_{-INFINITY, -INFINITY}, domain_hi_{INFINITY, INFINITY};
  double dt_ = 1e-6;
  double time_ = 0.0;
  std::int64_t step_ = 0;
  int threads_ = 1;
  PairKernel pair_kernel_ = PairKernel::Simd;
  double skin_ = 1e-4;
  std::int64_t sort_interval_ = 2000;
  std::int64_t rebuilds_ = 0;
  bool lists_valid_ = false;
  bool forces_valid_ = false;
  std::vector<std::pair<std::int64_t, Observer>> observers_;

  // Verlet bookkeeping
  std::vector<double> x_ref_, y_ref_;
  std::vector<double> wall_travel_;
  double max_disp_ = 0.0;
  std::vector<HistoryEntry> pending_pair_history_, pending_wall_history_;
  bool pending_history_ = false;

  // Disk–disk slots: the pair list, each pair's history and its last forces.
  PairList pairs_;
  std::vector<double> h_fs_, h_mr_;
  // Each pair's constants, worked out once per list build: the same values the contact law
  // would compute every step (masses and radii do not change), so the results are the same bits.
  PairConstants s_const_;
  std::vector<SlotForces> s_out_;
  std::vector<std::uint8_t> s_touch_;
  std::vector<std::uint32_t> tr_start_, tr_slot_;  // slots where each disk is the second body

  // Disk–wall slots, laid out by particle.
  std::vector<std::uint32_t> w_particle_, w_wall_, w_row_start_;
  std::vector<double> wh_fs_, wh_mr_;
  std::vector<double> ws_fx_, ws_fy_, ws_tq_, ws_mr_, ws_cx_, ws_cy_;  // force/torque on disk
  std::vector<std::uint8_t> ws_touch_;

  // How the drift, the pair slots and the gather are split among the threads: contiguous
  // ranges that follow each thread's measured time (balanced_split.hpp); never results.
  BalancedSplit drift_split_, pair_split_{8}, gather_split_;
  std::vector<double> thread_max_d2_;
};

// Delta t = f sqrt(m_min / k_n) (docs/model.md §4); f > 0.3 is refused unless forced.
double stableTimeStep(double min_mass, double kn, double fraction, bool force = false);

}  // namespace regolith::core
