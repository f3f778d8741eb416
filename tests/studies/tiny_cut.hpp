#pragma once
// The studies tests' small cutting run: ~120 disks in a 3 cm x 1.2 cm bin, a 5 mm cut of 2 mm,
// and its consolidated ground made from the loose lattice.
#include <filesystem>
#include <string>

#include "core/checkpoint.hpp"
#include "studies/consolidation.hpp"
#include "studies/manifest.hpp"
#include "studies/scenario.hpp"
#include "tests/studies/test_lattice.hpp"

namespace regolith::test_support {

inline const char* kTinyCut = R"(schema = 1
[study]
name = "tiny-cut"
scenario = "cutting"
root_seed = 7
[specimen]
length = 0.03
height = 0.012
[consolidation]
max_time = 0.03
min_time = 0.0
wall_margin = 0.005
[cutting]
depth = 0.005
speed = 0.05
acceleration_time = 0.01
travel = 0.002
energy_at = 0.0015
snapshot_interval = 0.001
blade_above_surface = 0.01
smoothing_window = 2e-4
)";

// The tiny cut's parameters; `extra` goes on in its [cutting] table (or opens another).
inline studies::ParamSet tinyCutParams(const std::string& extra = "") {
  return studies::expand(studies::parseManifest(std::string(kTinyCut) + extra, "tiny.toml"))[0].params;
}

// Consolidates the lattice "specimen" under the tiny cut's parameters into root/ground;
// returns the consolidated ground's path.
inline std::string makeTinyGround(const std::filesystem::path& root) {
  std::filesystem::create_directories(root / "ground");
  core::Material mat;
  core::World w(mat, core::builtinEnvironment("terrestrial"));
  addLattice(w, {.rows = 8, .cols = 13, .x0 = 0.6, .shift = 0.2}, mat.density);
  studies::addBin(w, 0.03, 0.036, 1.0, 0.0);
  core::writeCheckpoint(w, (root / "specimen.h5").string());
  studies::JobContext ctx;
  ctx.dir = (root / "ground").string();
  studies::runConsolidation(tinyCutParams(), (root / "specimen.h5").string(), ctx);
  return (root / "ground" / "consolidated.h5").string();
}

}  // namespace regolith::test_support
