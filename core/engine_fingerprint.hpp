#pragma once
// A fingerprint of the engine's arithmetic: the state hash of a small fixed workload that goes
// through the contact law's branches (touching and apart, the vdW attraction, the dashpot's
// clamp, sticking and sliding, the rolling spring and its cap), fixed and moving walls, list
// rebuilds and re-sorts, and the integrator, in both built-in environments. Two binaries with
// the same fingerprint step this workload to the same bits. Run ids leave out the code version,
// so a run's record carries it: a study resumed by another binary can tell whether its engine
// still computes the same. The scenarios' own code (studies/) is not covered.
#include <cstdint>

#include "core/contact_law.hpp"
#include "core/world.hpp"

namespace regolith::core {

// Of the given material (Table 1 by default) in both built-in environments; about 1e6
// particle-steps, a few tens of ms. `regolith --version` prints it.
std::uint64_t engineFingerprint(const Material& material = Material{});

// Of the given material in one environment (a run's own): half the work of the above.
std::uint64_t engineFingerprint(const Material& material, const Environment& environment);

// The workload those hash the state of, stepped (for tests: that it stays stable).
World fingerprintWorkload(const Material& material, const Environment& environment);

}  // namespace regolith::core
