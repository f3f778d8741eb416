// The regolith-LAMMPS comparison's reductions (analysis/peer_report), on cuts with known values.
#include <gtest/gtest.h>

#include <cmath>

#include "peer_report.hpp"

using namespace regolith;

namespace {
PeerCut cut(double g, const std::string& name, const std::string& code, double w) {
  return {.gravity = g, .case_name = name, .code = code, .dir = "", .description = "", .values = {{"energy_J_per_m", w}}};
}
}  // namespace

TEST(PeerReport, RatioIsRegolithOverLammpsOfOneCase) {
  const std::vector<PeerCut> cuts = {cut(1, "same", "regolith", 6.0), cut(1, "same", "lammps", 5.0),
                                     cut(5, "same", "regolith", 9.0)};
  EXPECT_DOUBLE_EQ(peerRatio(cuts, 1, "same", "energy_J_per_m"), 1.2);
  EXPECT_TRUE(std::isnan(peerRatio(cuts, 5, "same", "energy_J_per_m")));  // no LAMMPS cut
  EXPECT_TRUE(std::isnan(peerRatio(cuts, 1, "same", "max_force_N_per_m")));  // no such value
}

// regolith's own spread: "same" and the nudged cuts of one gravity (not other cases, codes or
// gravities), their mean, sample sd and range, and LAMMPS's "same" against it.
TEST(PeerReport, SpreadIsRegolithsSameAndNudgedCutsBesideLammps) {
  const std::vector<PeerCut> cuts = {
      cut(1, "same", "regolith", 6.0),    cut(1, "nudge-1", "regolith", 5.0), cut(1, "nudge-2", "regolith", 7.0),
      cut(1, "pour", "regolith", 100.0),  cut(5, "nudge-1", "regolith", 50.0), cut(1, "same", "lammps", 6.5),
      cut(1, "nudge-1", "lammps", 99.0)};
  const PeerSpread s = peerSpread(cuts, 1, "energy_J_per_m");
  EXPECT_EQ(s.n, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 6.0);
  EXPECT_DOUBLE_EQ(s.sd, 1.0);
  EXPECT_DOUBLE_EQ(s.min, 5.0);
  EXPECT_DOUBLE_EQ(s.max, 7.0);
  EXPECT_DOUBLE_EQ(s.lammps, 6.5);
  EXPECT_TRUE(s.lammpsInside());
  const PeerSpread far = peerSpread({cut(1, "same", "regolith", 6.0), cut(1, "nudge-1", "regolith", 6.2),
                                     cut(1, "same", "lammps", 7.0)},
                                    1, "energy_J_per_m");
  EXPECT_FALSE(far.lammpsInside());
  EXPECT_EQ(peerSpread(cuts, 2, "energy_J_per_m").n, 0u);
}
