#pragma once
// How a repose run's record reads, for the scenario that writes it and the analysis that reads
// it alike.

namespace regolith::tables {

// A slump that left no slope: the disks spread less than one smallest diameter past the gate,
// so the face stood as the gate rose. A cohesive soil stands up to a critical height (Rankine:
// 4c/gamma tan(45 deg + phi/2)), which grows as gravity falls; such a slump gives no angle of
// repose. The run-out alone decides: a fit may still find a few points on the flat top's
// rough edge (repose-lunar, 1/6 g, seed 3: 3 points, 4.5 deg at R^2 0.45), which is no slope.
// A NaN run-out or d_min (not recorded) is no stood face.
inline bool reposeFaceStood(double runout_m, double d_min) { return runout_m < d_min; }

// The slump's viscous damping ratio: repose.damping_ratio where it is set (>= 0), else (-1, the
// default) the material's. The packing is made at the material's either way.
inline double slumpDampingRatio(double repose_xi, double material_xi) {
  return repose_xi >= 0 ? repose_xi : material_xi;
}

}  // namespace regolith::tables
