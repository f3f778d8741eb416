#pragma once
// A finished study folder read back from its files (summary.csv, the runs' run.json and CSV
// series, the consolidation cache): what figures, the report and the excavator check work from.
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tables/analytic_cut.hpp"
#include "tables/table_diff.hpp"

namespace regolith::analysis {

// The number a CSV cell holds; NaN when it holds none.
double toNumber(const std::string& s);

// Numeric columns of a CSV file by name (non-numbers read as NaN).
using Columns = std::map<std::string, std::vector<double>>;
Columns readColumns(const std::string& path);

struct StudyRun {
  std::string id, environment, seed;
  double gravity = 0;
  std::string dir;                                 // the run's folder
  std::string consolidated;                        // key of its consolidated ground in OUT/cache
  std::map<std::string, std::string> summary;      // its summary.csv row
  std::map<std::string, double> parameters;        // numeric resolved parameters from run.json
  std::string binary;                              // git commit of the regolith that made it
  double number(const std::string& column) const;  // summary value, NaN when absent
  double parameter(const std::string& name, double fallback) const;
};

// A cutting run's ground and blade as the earthmoving equation reads them (tables/analytic_cut),
// from its parameters, with the project's defaults where a run does not record one.
struct CutInputs {
  double density, void_ratio, depth, attack_deg, blade_mu;
};
CutInputs cutInputsOf(const StudyRun& r);
// The equation's force on run r's blade in r's ground at g_factor x 9.8 m/s^2, `depth` deep
// (r's own depth when NaN), by the planar wedge or the curved failure's lower bound.
tables::EarthmovingForce predictedCutFor(const tables::Envelope& e, const StudyRun& r, double g_factor,
                                         double depth = std::numeric_limits<double>::quiet_NaN(),
                                         tables::FailureSurface surface = tables::FailureSurface::planar_wedge);

struct StudyData {
  std::string dir, name, scenario;
  tables::CsvTable summary;
  std::vector<StudyRun> runs;             // in summary.csv order
  std::vector<double> gravities;          // sorted
  std::vector<std::string> environments;  // terrestrial first, then lunar, then others
  std::vector<std::string> seeds;
  std::vector<std::string> extra_axes;  // summary columns of other swept parameters (dotted)
  std::optional<tables::CsvTable> vdw, fits;
  std::optional<tables::CsvTable> mohr_coulomb;  // biaxial studies: the fitted peak envelopes
  std::string manifest_text;
  std::string cacheDir() const;  // DIR/../cache
  std::vector<const StudyRun*> select(const std::string& environment, double gravity) const;
};

// Throws std::runtime_error when DIR has no summary.csv.
StudyData loadStudy(const std::string& dir);

// The runs matching an --only filter (run-id prefixes or summary column=value terms, as for
// `regolith run`); the pooled tables keep their rows on the filtered values, or are left out
// where they pool over a filtered axis. A ManifestError names a column the summary lacks.
StudyData onlyRuns(const StudyData& s, const std::string& filter);

// How many runs each binary (git commit, from run.json) made, in the order first met. Run ids
// leave out the code version, so a study can hold runs of several binaries.
std::vector<std::pair<std::string, int>> runBinaries(const StudyData& s);

// Mean and sample standard deviation over seeds of a summary column at (environment, gravity).
struct Stat {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
Stat seedStat(const StudyData& s, const std::string& environment, double gravity,
              const std::string& column);
// The same over any runs (NaN values left out).
Stat runStat(const std::vector<const StudyRun*>& runs, const std::string& column);
// The same over values (NaN values left out; mean and sd NaN, n 0 when none is left).
Stat valuesStat(const std::vector<double>& values);

// Terrestrial first, then lunar, then any other environment: the order of every table and figure.
int environmentRank(const std::string& environment);

// The seeds' rows of vdw_fraction.csv (not its "mean" and "sd" rows): per share column
// ("force_fraction", ...), per gravity, the seeds' values (NaN cells left out). Empty without the table.
std::map<std::string, std::map<double, std::vector<double>>> seedShares(const StudyData& s);

// A cut's mean F_x over the second half of its travel, from its series.csv (NaN without one):
// the force once the heap has built, "the later values" the paper sets the initial peak against.
double laterForce(const StudyRun& r);

// Seed by seed at one gravity, lunar - terrestrial of a summary column (the seeds that ran in
// both environments; NaN values left out): the vdW increment the paper draws against gravity.
std::vector<double> pairedIncrements(const StudyData& s, double gravity, const std::string& column);

// "0.1667" -> "1/6"; other gravities as they print.
std::string gravityLabel(double g);

// The collection (.pvd) entries: (timestep, file path).
std::vector<std::pair<double, std::string>> readCollection(const std::string& pvd_path);

}  // namespace regolith::analysis
