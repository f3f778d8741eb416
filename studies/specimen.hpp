#pragma once
// Specimen generation by multi-layer under-compaction (UCM, Jiang, Konrad & Leroueil 2003;
// docs/procedures.md §1). A stage: cached by its parameters, shared by every run of a seed.
#include <string>
#include <vector>

#include "studies/parameters.hpp"
#include "studies/scenario.hpp"

namespace regolith::studies {

struct SpecimenReport {
  int n_particles = 0;
  double void_ratio = 0;                  // whole specimen, below the final plate height
  std::vector<double> layer_void_ratios;  // N equal strips, bottom first
  std::vector<double> layer_target;       // e_k each layer was compacted to
  int layers_unsettled = 0;               // layers that hit max_layer_time
  double simulated_time = 0, wall_time = 0, particle_steps = 0;
};

// Disk diameters drawn (counter-based, keyed by the replicate's seed) until their area
// reaches L H / (1 + e).
std::vector<double> drawDiameters(const ParamSet& p);

// Runs (or resumes from ctx's checkpoint) the generation; writes specimen.h5 and, last,
// specimen.json. Returns the report.
SpecimenReport generateSpecimen(const ParamSet& p, const JobContext& ctx);

}  // namespace regolith::studies
