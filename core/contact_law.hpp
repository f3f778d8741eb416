#pragma once
// The lunar regolith contact law (docs/model.md §2–3) as a small pure evaluator: it sees one
// contact's kinematics and history and returns forces. Neighbour lists, threads and
// accumulation live in the force loop (world.cpp).
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace regolith::core {

enum class CommonRadius { Harmonic, Mean };
enum class StiffnessReading { Contact, PerBall };
// Where a contact's tangential velocity and the torques of its tangential force are taken:
// on each disk's rim (r, the classic choice and the default), or at the contact point, the
// middle of the overlap (r - u_n/2), where a pair turning rigidly has no relative tangential
// velocity and the pair's two torques conserve angular momentum (docs/model.md: "the contact points");
// or as LAMMPS GRANULAR takes them, for a one-to-one check against it (docs/peer-cutting.md):
// the velocity on the rims, a pair's torques at the contact point, a wall's on the rim.
enum class LeverArm { Radius, ContactPoint, LammpsGranular };
// The normal force the sliding and rolling limits scale with: the spring's kn u_n (= F_n + F_v,
// the strength of Jiang et al.'s law, the default), or the spring and the dashpot together
// after the clamp, |F_n + F_v| (LAMMPS GRANULAR's Fncrit for a Hooke contact).
enum class LimitNormal { Elastic, Total };
// What the Coulomb limit caps: the tangential spring alone, the shear dashpot off while
// sliding (PFC's slip mode, the default); or the spring and the dashpot together, the spring
// set back so that their sum sits on the limit (LAMMPS's linear_history). With the default a
// sticking contact may carry |spring + dashpot| above mu times its normal force.
enum class SlidingCap { Spring, SpringAndDashpot };

// Material parameters with the defaults of docs/model.md (Table 1 and the marked choices).
struct Material {
  double density = 2600.0;        // kg/m^3, solid
  double kn = 7.5e7;              // N/m
  double ks = 5.0e7;              // N/m
  double friction = 1.0;          // disk–disk mu
  double rolling_beta = 1.3;      // B = beta * rbar
  double damping_ratio = 0.4;     // xi_n
  double shear_damping_ratio = 0.4;  // xi_s, off while sliding
  double rolling_kappa = 0.5;     // d(theta_r) = kappa (w_i - w_j) dt
  double rolling_damping = 0.0;   // xi_r of an optional rolling dashpot
  CommonRadius common_radius = CommonRadius::Harmonic;
  StiffnessReading stiffness_is = StiffnessReading::Contact;
  bool damping_clamp = true;      // F_n >= -F_v: the dashpot never pulls harder than adhesion
  LeverArm lever_arm = LeverArm::Radius;
  LimitNormal limit_normal = LimitNormal::Elastic;
  SlidingCap sliding_cap = SlidingCap::Spring;
  double thickness = 1.0;         // disk thickness t, m
};

// A named environment: whether the van der Waals branch acts, and its constants.
struct Environment {
  std::string name;
  bool vdw = false;
  double hamaker = 4.3e-20;          // J
  double layer_thickness = 1.5e-8;   // D, m
};

// The built-in environments (docs/model.md §5); throws std::invalid_argument for other names.
Environment builtinEnvironment(std::string_view name);
std::vector<std::string> builtinEnvironmentNames();

CommonRadius commonRadiusByName(std::string_view name);
StiffnessReading stiffnessReadingByName(std::string_view name);
LeverArm leverArmByName(std::string_view name);
LimitNormal limitNormalByName(std::string_view name);
SlidingCap slidingCapByName(std::string_view name);
std::string_view name(CommonRadius c);
std::string_view name(StiffnessReading s);
std::string_view name(LeverArm a);
std::string_view name(LimitNormal l);
std::string_view name(SlidingCap c);

// Surface of a rigid wall: per-wall friction and switches (docs/model.md §3).
struct WallSurface {
  double friction = 0.0;
  bool rolling = false;
  bool vdw = false;
};

// Resolved coefficients of one family of contacts (disk–disk, or disk–one wall).
struct ContactLaw {
  double kn = 0, ks = 0, mu = 0, beta = 0, kappa = 0;
  double cn_coef = 0;     // c_n = cn_coef * sqrt(m_eff) = 2 xi_n sqrt(m_eff kn)
  double cs_coef = 0;     // c_s = cs_coef * sqrt(m_eff)
  double xi_r = 0;
  double vdw_pressure = 0;  // A t / (6 pi D^3): F_v = vdw_pressure * B; 0 without vdW
  bool rolling = true;
  bool clamp = true;
  CommonRadius common_radius = CommonRadius::Harmonic;
  // A disk's lever arm at a contact is r - shift * u_n: 0 on the rim, 0.5 at the contact
  // point; one shift for the tangential velocity, one for the torques. 0 leaves r - 0 * u_n = r
  // to the bit.
  double lever_shift = 0;
  double torque_lever_shift = 0;
  bool limit_on_total_normal = false;   // LimitNormal::Total
  bool cap_spring_and_dashpot = false;  // SlidingCap::SpringAndDashpot

  // The SIMD kernel carries the default readings only; the others take the scalar law.
  bool simdReads() const {
    return !limit_on_total_normal && !cap_spring_and_dashpot && torque_lever_shift == lever_shift;
  }

  double leverArm(double r, double overlap) const { return r - lever_shift * overlap; }
  double torqueArm(double r, double overlap) const { return r - torque_lever_shift * overlap; }
  double commonRadius(double ri, double rj) const {
    return common_radius == CommonRadius::Harmonic ? 2.0 * ri * rj / (ri + rj) : 0.5 * (ri + rj);
  }
  double contactWidth(double rbar) const { return beta * rbar; }
  double vdwForce(double rbar) const { return vdw_pressure * beta * rbar; }
  double rollingStiffness(double rbar) const {
    const double b = beta * rbar;
    return kn * b * b / 12.0;
  }
};

ContactLaw diskLaw(const Material& m, const Environment& env);
ContactLaw wallLaw(const Material& m, const Environment& env, const WallSurface& surface);

// Kinematics of one contact, i the first body, j the second (a wall is always j).
// n points from i to j, t is n turned +90 degrees.
struct ContactKinematics {
  double overlap;  // u_n > 0
  double rbar;     // common radius (the disk radius for a wall)
  double m_eff;    // effective mass (the disk mass for a wall)
  double vn;       // (v_j - v_i) . n at the contact points: > 0 separating
  double vt;       // (v_j - v_i) . t at the contact points, rotation included
  double dw;       // w_i - w_j
};

// History carried by a contact from step to step, kept in the contact's own frame.
struct ContactHistory {
  double fs = 0.0;  // tangential spring force on j along t
  double mr = 0.0;  // rolling spring moment on j (i receives -mr)
};

struct ContactForces {
  double fn;     // normal force on j along n, compression positive
  double fs;     // tangential force on j along t (spring, plus dashpot while sticking)
  double mr;     // rolling moment on j; i receives -mr
  bool sliding;  // the tangential spring sits on the Coulomb limit
};

// What the law needs of a contact that stays the same while its two bodies touch: worked out
// once per contact, not once per step. Each is the very product the step would form, so the
// forces are the same bits either way.
struct ContactConstants {
  double cn;        // normal dashpot c_n = cn_coef sqrt(m_eff)
  double cs;        // shear dashpot c_s = cs_coef sqrt(m_eff)
  double b;         // contact width B = beta rbar
  double kr_kappa;  // K_r kappa, K_r = kn B^2/12
  double cr;        // rolling dashpot 2 xi_r sqrt(I_eff K_r), I_eff = m_eff rbar^2 / 2
};

inline ContactConstants contactConstants(const ContactLaw& law, double rbar, double m_eff) {
  const double sqrt_m = std::sqrt(m_eff);
  const double b = law.beta * rbar;
  const double kr = law.kn * b * b / 12.0;
  const double i_eff = 0.5 * m_eff * rbar * rbar;
  return {law.cn_coef * sqrt_m, law.cs_coef * sqrt_m, b, kr * law.kappa,
          2.0 * law.xi_r * std::sqrt(i_eff * kr)};
}

// Evaluates the law for one step of length dt; dt = 0 reads forces without advancing history.
// Of k it reads the overlap and the velocities: rbar and m_eff are in c.
inline ContactForces evaluate(const ContactLaw& law, const ContactKinematics& k,
                              const ContactConstants& c, ContactHistory& h, double dt) {
  const double f_elastic = law.kn * k.overlap;
  const double f_vdw = law.vdw_pressure * c.b;

  // Normal: spring minus the constant vdW attraction plus the dashpot, net pull <= F_v.
  double fn = f_elastic - f_vdw - c.cn * k.vn;
  if (law.clamp && fn < -f_vdw) fn = -f_vdw;

  // The normal force the limits scale with (LimitNormal); the elastic one is kn u_n itself.
  const double f_limit = law.limit_on_total_normal ? std::abs(fn + f_vdw) : f_elastic;

  // Tangential: incremental spring, strength mu kn u_n = mu (F_n + F_v) by default.
  double fs = h.fs - law.ks * k.vt * dt;
  const double fs_max = law.mu * f_limit;
  bool sliding = false;
  double fs_total;
  if (law.cap_spring_and_dashpot) {
    fs_total = fs - c.cs * k.vt;
    if (std::abs(fs_total) > fs_max) {
      sliding = true;
      if (fs == 0.0) {
        fs_total = 0.0;  // as LAMMPS: a spring at rest gives no sliding force
      } else {
        fs_total = std::copysign(fs_max, fs_total);
        fs = fs_total + c.cs * k.vt;
      }
    }
  } else if (std::abs(fs) > fs_max) {
    fs = std::copysign(fs_max, fs);
    sliding = true;
    fs_total = fs;  // PFC "slip" mode: no shear dashpot while sliding
  } else {
    fs_total = fs - c.cs * k.vt;
  }
  h.fs = fs;

  // Rolling: elastic-perfectly plastic moment, K_r = kn B^2/12, cap kn u_n B/6 (by default).
  double mr_total = 0.0;
  if (law.rolling) {
    double mr = h.mr + c.kr_kappa * k.dw * dt;
    const double mr_max = f_limit * c.b / 6.0;
    bool rolling_plastic = false;
    if (std::abs(mr) > mr_max) {
      mr = std::copysign(mr_max, mr);
      rolling_plastic = true;
    }
    h.mr = mr;
    mr_total = mr;
    if (law.xi_r > 0.0 && !rolling_plastic) mr_total += c.cr * law.kappa * k.dw;
  }
  return {fn, fs_total, mr_total, sliding};
}

inline ContactForces evaluate(const ContactLaw& law, const ContactKinematics& k,
                              ContactHistory& h, double dt) {
  return evaluate(law, k, contactConstants(law, k.rbar, k.m_eff), h, dt);
}

}  // namespace regolith::core
