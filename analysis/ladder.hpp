#pragma once
// `regolith ladder DIR...`: one cutting experiment at several disk sizes (a resolution ladder),
// set side by side: each rung's results as mean +/- sd over its seeds with n, the vdW shares
// seed by seed, and each rung against the finest. Reads the studies' outputs only.
#include <map>
#include <string>
#include <vector>

#include "analysis/charts.hpp"
#include "analysis/report.hpp"
#include "analysis/study_data.hpp"

namespace regolith::analysis {

// The parameters that make two rungs one experiment; rungs differing in any of them are refused.
inline const std::vector<std::string> kLadderExperiment = {
    "cutting.speed",           "cutting.acceleration_time", "cutting.travel",      "cutting.depth",
    "cutting.attack_angle",    "cutting.energy_at",         "cutting.mean_force_from",
    "cutting.mean_force_to",   "specimen.length",           "specimen.height"};

struct LadderRung {
  StudyData study;
  double d_min = 0, d_max = 0;  // m
  std::string label;            // "4.0-5.33 mm"
  std::map<std::string, std::map<double, std::vector<double>>> shares;  // seedShares(study)
};

// The studies as rungs, finest disks first. Throws std::runtime_error naming the folder, run
// and parameter where a study is not a cutting study, mixes disk sizes, repeats another rung's
// size, or differs from the first rung in a kLadderExperiment parameter.
std::vector<LadderRung> loadLadder(const std::vector<std::string>& dirs);

// The ladder's tables (by size; vdW shares, beside the paper's where `reference_dir`'s
// paper_cutting.csv has them; each rung over the finest), as report blocks.
std::vector<ReportBlock> ladderBlocks(const std::vector<LadderRung>& rungs, const std::string& reference_dir);

// Per gravity, the initial peak, the mean force, W and the vdW shares against the mean disk
// diameter, a line per environment (per share), sd bars where a rung has several seeds.
std::vector<ChartPanel> ladderPanels(const std::vector<LadderRung>& rungs);

// Writes OUT/ladder.md, OUT/ladder.csv (one row per rung, gravity, environment and quantity: n,
// mean, sd) and, with `draw`, OUT/ladder.png (ladderPanels, 4 a row). Returns 0, or 2 with the
// error logged.
int runLadder(const std::vector<std::string>& dirs, const std::string& out, const std::string& reference_dir,
              bool draw = true);

}  // namespace regolith::analysis
