#pragma once
// The fundamental earthmoving equation (Reece 1964; McKyes, Soil Cutting and Tillage, 1985):
// the force on a wide blade cutting a Mohr-Coulomb soil, from a rigid soil wedge in front of
// it that slides on a plane failure surface. Per metre of blade width:
//
//   P = gamma d^2 N_gamma + c d N_c + c_a d N_ca + q d N_q,        D = cos(a + delta) + sin(a + delta) cot(b + phi)
//   N_gamma = (cot a + cot b) / (2 D)     N_c  = (1 + cot b cot(b + phi)) / D
//   N_q     = (cot a + cot b) / D         N_ca = (1 - cot a cot(b + phi)) / D
//
// with a the blade's rake angle from the horizontal (90 deg: vertical), b the failure plane's
// angle from the horizontal, chosen to minimise P; P acts at delta from the blade's normal, so
// the horizontal force (the cutting resistance) is P sin(a + delta). A pure function: no study,
// no files. The inertial term of the full equation (gamma v^2 d / g N_a) is left out: it is
// v^2 / (g d) of the weight term, below 1e-3 at the paper's 0.01 m/s even at 1/6 g.
namespace regolith::tables {

struct EarthmovingInputs {
  double unit_weight = 0;      // gamma = rho_bulk g, N/m^3
  double depth = 0;            // d, m
  double rake_deg = 90;        // a, blade to the horizontal
  double blade_friction_deg = 0;  // delta, soil on blade
  double adhesion = 0;         // c_a, Pa
  double friction_deg = 0;     // phi, soil
  double cohesion = 0;         // c, Pa
  double surcharge = 0;        // q on the surface in front of the blade, Pa
};

struct EarthmovingForce {
  double failure_angle_deg = 0;  // b
  double total = 0;              // P, N/m, at delta from the blade normal
  double horizontal = 0;         // P sin(a + delta): the cutting resistance
  double vertical = 0;           // P cos(a + delta), positive pressing the blade down
  // The horizontal force's four parts: weight, cohesion, adhesion, surcharge.
  double weight_part = 0, cohesion_part = 0, adhesion_part = 0, surcharge_part = 0;
};

// The force for a given failure plane angle b (degrees); NaN where the wedge cannot stand
// (b + phi >= 180 deg, or D <= 0).
EarthmovingForce earthmovingForceAt(const EarthmovingInputs& in, double failure_angle_deg);

// The same for the b that minimises P (the passive failure the soil chooses), found by a scan
// over 0.1..89.9 deg and Brent's method around its best point.
EarthmovingForce earthmovingForce(const EarthmovingInputs& in);

// Coulomb's passive earth pressure coefficient for a vertical wall with wall friction delta and a
// level backfill: the textbook limit of the equation above (c = c_a = q = 0, a = 90 deg), whose
// thrust is P = gamma d^2 Kp / 2.
double coulombPassiveCoefficient(double friction_deg, double wall_friction_deg);

// Passive pressure on a wall with friction delta and a level surface from a statically
// admissible stress field (Lancellotta, Geotechnique 52(8), 2002, for a vertical wall; the same
// construction for a leaning wall as Mylonakis, Kloukinas and Papantonopoulos, Soil Dyn. Earthq.
// Eng. 27, 2007): a Rankine zone under the surface, a fan of characteristics from the wall's top,
// and a zone along the wall whose stress meets it at delta. The wall's normal stress is Kp
// times the overburden at that depth, with
//   Kp = cos(delta) / (1 - sin(phi)) (cos(delta) + sqrt(sin^2 phi - sin^2 delta)) exp(2 theta tan phi),
//   theta = (asin(sin delta / sin phi) + delta) / 2 - lean,
// lean the wall's tilt from vertical (positive: its top leans back from the soil, the blade's
// attack angle). Rankine's tan^2(45 + phi/2) for a smooth vertical wall; Prandtl's bearing
// capacity factor N_q = exp(pi tan phi) tan^2(45 + phi/2) for a smooth "wall" lying face down
// (lean -90 deg). The fan is exact for a weightless soil; with weight, the overburden at each
// depth stands in for the surcharge (the papers' approximation, close to Sokolovski's
// characteristics). Wall friction curves the failure surface, which the planar wedge above
// cannot follow: for a rough wall in a dense soil the wedge, an upper bound, overestimates the
// passive force by far (its horizontal Kp is 1.8 x this one at phi = 41.8 deg, delta = 26.6 deg,
// on a vertical wall). A wall rougher than the soil shears in the soil: delta is capped at phi.
// A wall leaning back past the wall zone's principal axes (theta < 0, about 34 deg for a blade of
// mu 0.5 in the calibrated soils) would need the fan to turn back; there a stress discontinuity
// from the wall's top turns the axes by -theta instead, and exp(2 theta tan phi) becomes the
// ratio of the mean stresses across it, (cos rho - S) / (cos rho + S), sin rho = sin phi
// cos(theta), S = sin phi sin(-theta) (equal to first order). NaN for phi <= 0, |lean| >= 90
// deg, or a discontinuity that would not dip into the soil above the face.
double lowerBoundPassiveCoefficient(double friction_deg, double wall_friction_deg, double wall_lean_deg = 0.0);

// The force per metre on a blade at in.rake_deg from that stress field, in the parts of
// EarthmovingForce: the normal force on the face (d / cos(lean) long) is weight gamma d^2 Kp /
// (2 cos lean); cohesion by Caquot's corresponding states (c acts as an all-round pressure
// c cot phi; Bell's 2 c d sqrt(Kp) for a smooth vertical blade), (Kp - 1) c cot(phi) d / cos(lean);
// surcharge Kp q d / cos(lean); the thrust leans delta from the normal. The states' theorem also
// lends the blade an adhesion c tan(delta) / tan(phi) that a frictional blade lacks: for c > 0
// and delta > 0 the cohesion part is an estimate. Adhesion is not taken (NaN if given), nor a
// lean the field cannot reach (NaN); failure_angle_deg is NaN (the surface is curved).
EarthmovingForce lowerBoundCut(const EarthmovingInputs& in);

// How far ahead of where the blade meets the surface that field's failure surface reaches it:
// the slip line from the tip, straight across the zone along the blade, a log spiral through the
// fan (or, past it, a kink at the discontinuity), straight at 45 deg - phi/2 through the Rankine zone. The field's geometry is that of a
// weightless soil, so the reach depends on neither gravity, cohesion nor surcharge. d cot(45 deg
// - phi/2) for a smooth vertical blade; where the fan closes, the planar wedge's span. NaN where
// lowerBoundCut is.
double lowerBoundSurfaceReach(const EarthmovingInputs& in);

// The height above the blade tip where that force acts, for a blade `depth` deep: the weight
// part's pressure rises with depth (its resultant at d/3), the cohesion and surcharge parts' are
// uniform (at d/2). So a cohesive soil's arm falls from d/2 toward d/3 as gravity grows.
double lowerBoundResultantHeight(const EarthmovingForce& f, double depth);

}  // namespace regolith::tables
