#pragma once
// The regolith-LAMMPS cutting comparison (make peer-cutting, docs/peer-cutting.md), read from
// the cuts' outputs: a folder whose cases.csv lists each cut (gravity, case, code, dir,
// description; dir relative to the folder, holding result.json and series.csv).
#include <map>
#include <string>
#include <vector>

namespace regolith {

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

// Writes OUT/comparison.csv (every cut), OUT/ratios.csv (regolith / LAMMPS per gravity and
// case), OUT/packing.csv (the original gap split into packing and law), OUT/peer_cutting.png
// (F_x and W against blade travel, both codes on the same ground, a panel per gravity) and
// OUT/peer_cutting.md.
void writePeerReport(const std::string& folder, const std::string& out);

}  // namespace regolith
