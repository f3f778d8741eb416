#pragma once
// The paper's cutting results (data/paper/paper_cutting.csv), row by row, beside a cutting
// study's: our value with its spread over seeds, and whether the paper's statement holds.
// Pure: works on the study's outcomes gathered once (`cuttingOutcomes`), so the rules that
// judge each row are tested on numbers made up for the purpose.
#include <map>
#include <string>
#include <vector>

#include "tables/table_diff.hpp"

namespace regolith::analysis {

struct StudyData;

// Per environment and gravity, a summary column's values over the seeds (and
// "later_force_N_per_m", laterForce() of each run with a series); per gravity, the seeds' vdW
// shares ("force", "moment", "energy", "mean_force").
struct CuttingOutcomes {
  using BySeed = std::vector<double>;
  std::vector<double> gravities;  // sorted
  std::map<std::string, std::map<std::string, std::map<double, BySeed>>> column;  // column, env, g
  std::map<std::string, std::map<double, BySeed>> share;                          // share, g
};

CuttingOutcomes cuttingOutcomes(const StudyData& s);

enum class Verdict { Holds, DoesNotHold, NotMeasured };
std::string_view name(Verdict v);  // "holds", "does not hold", "not measured"

struct ClaimRow {
  std::string quantity, gravity, environment;  // as the paper's row names them
  std::string paper;                           // its value or statement, with unit
  std::string ours;                            // mean ± sd (n), or the values behind a trend
  Verdict verdict = Verdict::NotMeasured;
  std::string basis;                           // the rule applied, or why nothing was measured
};

// A number of the paper's agrees with ours when it lies within two standard deviations over
// seeds, or within a quarter of itself, whichever is wider (one seed has no spread).
inline constexpr double kRelativeAgreement = 0.25;

// One row per row of the paper's table (quantity, gravity, environment, value, unit, ...).
std::vector<ClaimRow> judgePaperCutting(const CuttingOutcomes& o, const tables::CsvTable& paper);

}  // namespace regolith::analysis
