#pragma once
// The disk–disk half of the force loop: for each slot of the pair list, the two disks'
// geometry and relative motion, the contact law, and the slot's forces and history. World
// calls it over blocks of slots from its threads; every slot is independent of the others.
//
// Two paths, the same bits. `pairForcesScalar` is the reference: one slot at a time through
// `evaluate` (contact_law.hpp). `pairForcesSimd` runs the same law on Highway vectors, several
// slots per instruction, with the law's branches (no contact, sliding, rolling cap, clamp) as
// masks and selects. Each lane performs the same IEEE operations in the same order as the
// reference (the build forbids FMA contraction; vector sqrt and division are correctly
// rounded), so both paths give identical forces, histories and state hashes. Highway was
// chosen over xsimd and std::experimental::simd because it gathers and interleaves doubles
// portably and picks the widest instruction set of the running machine (AVX-512 where there
// is one, else AVX2, the build's baseline) with one binary and no change of results.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/contact_law.hpp"

namespace regolith::core {

// Force on the second body, torques on the first and the second: side by side, so the
// gather's scattered reads of a slot touch one cache line, not three.
struct alignas(32) SlotForces {
  double fx = 0, fy = 0, ti = 0, tj = 0;
};

// Each pair's constants (ContactConstants), one array per field so that vector lanes load
// neighbouring slots together.
struct PairConstants {
  std::vector<double> cn, cs, b, kr_kappa, cr;
  void resize(std::size_t n);
  void set(std::size_t s, const ContactConstants& c) {
    cn[s] = c.cn;
    cs[s] = c.cs;
    b[s] = c.b;
    kr_kappa[s] = c.kr_kappa;
    cr[s] = c.cr;
  }
  ContactConstants at(std::size_t s) const { return {cn[s], cs[s], b[s], kr_kappa[s], cr[s]}; }
};

// What one pass over the slots reads and writes; arrays indexed by disk or by slot.
struct PairSlotsView {
  const double *x, *y, *r, *vx, *vy, *w;  // disks
  const std::uint32_t *first, *second;    // slot -> its two disks
  const double *cn, *cs, *b, *kr_kappa, *cr;
  double *h_fs, *h_mr;  // history, advanced in place
  SlotForces* out;
  std::uint8_t* touch;  // 1 where the pair touches
};

enum class PairKernel { Scalar, Simd };
PairKernel pairKernelByName(std::string_view name);  // "scalar" | "simd"; throws otherwise
std::string_view name(PairKernel k);

// Slots [begin, end) for a step of length dt (0: forces read, history kept as it is).
// `pairForces` takes the scalar law for the readings the SIMD path does not carry.
void pairForcesScalar(const ContactLaw& law, const PairSlotsView& v, double dt, std::size_t begin,
                      std::size_t end);
void pairForcesSimd(const ContactLaw& law, const PairSlotsView& v, double dt, std::size_t begin,
                    std::size_t end);
inline void pairForces(PairKernel k, const ContactLaw& law, const PairSlotsView& v, double dt,
                       std::size_t begin, std::size_t end) {
  const bool simd = k == PairKernel::Simd && law.simdReads();
  (simd ? pairForcesSimd : pairForcesScalar)(law, v, dt, begin, end);
}

// The instruction set the SIMD path runs on this machine ("AVX2", "AVX3", ...) and its width.
std::string simdTarget();
std::size_t simdLanes();

// Every instruction set this binary carries a SIMD path for and this machine can run; a test
// runs the kernel on each (`withSimdTarget`) to show that they agree to the bit.
std::vector<std::string> simdTargetsAvailable();
// Runs `body` with the SIMD path forced onto the named target, then restores the choice.
void withSimdTarget(const std::string& target, void (*body)(void*), void* context);

}  // namespace regolith::core
