#pragma once
// The regolith-LAMMPS cutting comparison (make peer-cutting, docs/peer-cutting.md), read from
// the cuts' outputs: a folder whose cases.csv lists each cut (gravity, case, code, dir,
// description; dir relative to the folder, holding result.json and series.csv).
#include <map>
#include <string>
#include <vector>

#include "analysis/colormap.hpp"

namespace regolith::analysis {

struct PeerCut {
  double gravity = 0;
  std::string case_name, code, dir, description;
  std::map<std::string, double> values;  // the compared reductions of result.json
};

// The reductions the comparison sets side by side, in order.
const std::vector<std::string>& peerCompared();

// cases.csv and each listed cut's result.json. Throws naming the file (and line) when a listed
// cut has no result or cases.csv is malformed.
std::vector<PeerCut> readPeerCuts(const std::string& folder);

// regolith / LAMMPS of one reduction for a gravity and case; NaN when either is missing.
double peerRatio(const std::vector<PeerCut>& cuts, double gravity, const std::string& case_name,
                 const std::string& value);

// regolith against itself under one reading of the law: the reading's cut on the exported
// ground (case `reading`; "same" for the default) and its nudged cuts (case "nudge-*" for the
// default, `reading`-nudge-* for another: the same cut, the blade speed changed in its 9th digit
// or so), which part chaotically; beside them LAMMPS's cut of case "same". n = 0 where regolith
// has none.
struct PeerSpread {
  std::size_t n = 0;
  double mean = 0, sd = 0, min = 0, max = 0;  // over regolith's cuts (sd: sample, 0 for one)
  double lammps = 0;                           // NaN without LAMMPS's cut
  // LAMMPS against itself: its cut of case "same" and its nudged cuts (cases "lammps-nudge-*",
  // both codes with the blade speed nudged); n 0 and NaNs without them.
  std::size_t lammps_n = 0;
  double lammps_mean = 0, lammps_sd = 0;
  bool lammpsInside() const { return lammps >= min && lammps <= max; }
  // LAMMPS's mean less regolith's in their combined standard error, sqrt(sd^2/n + sd_L^2/n_L)
  // (Welch's t); NaN unless each code has two cuts or more.
  double gapInStandardErrors() const;
};
PeerSpread peerSpread(const std::vector<PeerCut>& cuts, double gravity, const std::string& value,
                      const std::string& reading = "same");

// The figure's colour of each code's curves ("regolith", "lammps").
Rgb peerCodeColour(const std::string& code);

// Writes OUT/comparison.csv (every cut), OUT/ratios.csv (regolith / LAMMPS per gravity and
// case), OUT/packing.csv (the original gap split into packing and law), OUT/peer_cutting.png
// (F_x and W against blade travel, both codes on the same ground, a panel per gravity),
// OUT/spread.csv (peerSpread, where nudged cuts exist) and OUT/peer_cutting.md.
void writePeerReport(const std::string& folder, const std::string& out);

}  // namespace regolith::analysis
