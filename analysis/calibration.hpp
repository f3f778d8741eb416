#pragma once
// How close a calibration study comes to the paper's values (paper_calibration.csv), for each
// choice of the model's open parameters it sweeps (rolling kappa, stiffness reading, ...): the
// scores the defaults are chosen by (issue 6).
#include <map>
#include <string>
#include <vector>

#include "analysis/paper_reference.hpp"
#include "analysis/study_data.hpp"
#include "tables/reductions.hpp"

namespace regolith::analysis {

// The deviator q = sigma_1 - sigma_3 at the peak that the Mohr-Coulomb envelope (phi, c) gives
// at confining stress sigma_3: sigma_1 = sigma_3 N + 2 c sqrt(N), N = tan^2(45 deg + phi/2).
double envelopeDeviator(double phi_deg, double cohesion_kPa, double sigma3_kPa);

// One choice (a value of each swept axis besides sigma_3 or the damping ratio), over every
// environment and seed the study has for it.
struct ChoiceScore {
  std::string label;                        // "kappa 0.5, per_ball"; "as run" when none swept
  std::map<std::string, std::string> axes;  // the choice's axis values
  // Biaxial: root mean square over runs of (q_peak - q_paper) / q_paper, each environment's
  // runs against that environment's envelope; per environment and over all.
  std::map<std::string, double> rms_by_environment;
  double rms = 0;
  // Repose: the mean angle of the settled terrestrial runs at the paper's damping ratio (all
  // gravities: the paper found none matters), their spread, and the range over every damping.
  double angle_deg = 0, angle_sd = 0, min_deg = 0, max_deg = 0;
  std::size_t n = 0;  // runs scored
};

// Biaxial studies: from each run's confining_kPa and peak_deviator_kPa.
std::vector<ChoiceScore> scoreBiaxial(const StudyData& s, const PaperCalibration& paper);

// Repose studies: from each run's repose_angle_deg, material.damping_ratio and settled.
std::vector<ChoiceScore> scoreRepose(const StudyData& s, const PaperCalibration& paper);

// Whether a repose study's angle rises with damping, as the paper's does, seed by seed: the
// slump is chaotic, so a trend counts only against the scatter between seeds. Where the study
// sweeps the slump's own damping each seed's angles come from one packing (a paired comparison).
struct SeedTrend {
  std::string seed;
  std::map<double, double> angle_by_damping;  // settled runs only
  tables::MeanSpread angle;                           // over its dampings
  tables::LinearFit fit;                              // angle (deg) against the damping ratio
  bool has_fit() const { return fit.n >= kMinDampings; }
  static constexpr std::size_t kMinDampings = 3;
};
struct DampingTrend {
  std::string label;              // "terrestrial, g = 5" and any other axes
  std::vector<double> dampings;   // every damping a seed has, ascending
  std::vector<SeedTrend> seeds;   // in the study's order of seeds
  tables::MeanSpread slope;               // of the seeds' fitted slopes (deg per unit damping)
  std::map<double, tables::MeanSpread> angle_by_damping;  // over seeds
  // Student's t of the mean slope over the seeds: mean / (sd / sqrt(n)).
  double slopeT() const;
  // The mean slope is above zero at one-sided 95 % confidence: slopeT() over the t
  // distribution's 95th percentile with n - 1 degrees of freedom; at least 2 seeds.
  bool rises() const;
  static constexpr double kConfidence = 0.95;
};
// The one-sided critical t for `seeds` values' mean at DampingTrend::kConfidence (n - 1
// degrees of freedom); infinite for fewer than 2.
double slopeTCritical(std::size_t seeds);
// One trend per environment, gravity and other swept axes.
std::vector<DampingTrend> dampingTrends(const StudyData& s);
// The one-sided upper confidence bound of a mean slope at DampingTrend::kConfidence:
// mean + t sd / sqrt(n), n - 1 degrees of freedom; infinite under 2 values. A rise steeper
// than this is ruled out: what a trend that was not detected still says.
double slopeUpperBound(const tables::MeanSpread& slope);

// The rise with damping at every gravity together (the paper's angle does not depend on
// gravity, so its rise is one effect): each seed's fitted slopes at the gravities it has,
// averaged, and the seeds' mean weighed against their scatter. A seed's packings at the
// gravities come from its one specimen, so the seeds, not the seed-gravity series, are the
// sample (as for a choice's effect).
struct PooledSeedSlope {
  std::string seed;
  std::map<double, double> slope_by_gravity;  // fitted slopes (deg per unit damping)
  double mean = 0;                            // over its gravities
};
struct PooledDampingTrend {
  std::string label;                   // "terrestrial" and any other axes
  std::vector<double> gravities;       // those with a fitted slope, ascending
  std::vector<PooledSeedSlope> seeds;  // seeds with a fitted slope, in the study's order
  std::size_t series = 0;              // seed-gravity slopes averaged
  tables::MeanSpread slope;                    // of the seeds' means (deg per unit damping)
  double slopeT() const;
  bool rises() const;  // as DampingTrend::rises
};
// One per environment and other swept axes, where slopes were fitted at more than one gravity.
std::vector<PooledDampingTrend> pooledDampingTrends(const StudyData& s);

// Whether a repose study's angle depends on gravity (the paper: no significant change from 1/6
// to 5 g), seed by seed: each seed's mean angle at each gravity over the dampings it has at
// every gravity (so each comparison is on the same packing and dampings), its least-squares
// slope against log10 g, and the seeds' mean slope weighed against their scatter.
struct SeedGravityTrend {
  std::string seed;
  std::vector<double> dampings;            // those averaged: the seed has each at every gravity
  std::map<double, double> angle_by_gravity;  // mean over `dampings`
  tables::LinearFit fit;                           // angle (deg) against log10 g
};
struct GravityTrend {
  std::string label;               // "terrestrial" and any other axes
  std::vector<double> gravities;   // every gravity a seed has, ascending
  std::vector<SeedGravityTrend> seeds;  // seeds with at least 2 gravities, in the study's order
  tables::MeanSpread slope;                // of the seeds' slopes (deg per decade of g)
  std::map<double, tables::MeanSpread> angle_by_gravity;  // over seeds
  // Student's t of the mean slope over the seeds: mean / (sd / sqrt(n)).
  double slopeT() const;
  // The |t| a dependence must pass: two-sided 95 % (n - 1 degrees of freedom); infinite under 2 seeds.
  double slopeTCritical() const;
  // The mean slope differs from zero at two-sided 95 % confidence; at least 2 seeds. Not
  // detecting a dependence bounds it only as far as the scatter allows.
  bool depends() const;
};
std::vector<GravityTrend> gravityTrends(const StudyData& s);
// How much one of a calibration study's model choices (κ, the stiffness reading: any other
// swept axis) moves its result: each run at `value` beside the run at `reference` (the axis's
// first value in the study) that matches it in everything else (environment, gravity, seed,
// damping, confining stress, the other axes). Repose: the settled angle, the difference in
// degrees. Biaxial: the peak deviator, the difference in % of the reference's (it scales with
// sigma_3). Seeds scatter (a slump is chaotic), so a difference counts only against the
// scatter of the pairs: Student's t of their mean, two-sided 95 %. A seed's pairs share its
// specimen (or, for a choice that acts from the specimen on, its two specimens), so they are not
// independent of one another: the effect must also stand seed by seed, on each seed's mean.
struct ChoicePair {
  std::string context, seed;  // "terrestrial, g = 5, per_ball" and the seed
  double at_reference = 0, at_value = 0;  // deg (repose) or kPa (biaxial)
  double difference = 0;                  // deg, or % of at_reference
};
struct ChoiceEffect {
  std::string axis, reference, value;
  bool relative = false;          // differences in % (biaxial), else in degrees
  std::vector<ChoicePair> pairs;  // in the study's order of runs
  tables::MeanSpread difference;          // of the pairs' differences
  tables::MeanSpread seed_difference;     // of each seed's mean difference, over the seeds
  double t() const;               // mean / (sd / sqrt(n)); NaN under 2 pairs
  double tCritical() const;       // two-sided 95 %, n - 1 degrees of freedom; infinite under 2
  double seedT() const;           // the same over the seeds' means
  double seedTCritical() const;
  // |t| over tCritical() (at least 2 pairs), and seedT() over seedTCritical() where there are at
  // least 2 seeds (with one, the pairs are all there is).
  bool differs() const;
  bool pairsAlone() const;        // the pairs' test passes but the seeds' does not
};
// One effect per other value of each swept axis besides the damping, the gate's Froude number
// and the confining stress; none where no run pairs (or for another scenario).
std::vector<ChoiceEffect> choiceEffects(const StudyData& s);

// Student's t quantile: the value a t with `dof` degrees of freedom stays under with
// probability p; infinite for dof < 1.
double studentTQuantile(double p, std::size_t dof);

// The index of the lowest score (rms for biaxial, |angle - paper| for repose) among those
// with runs; -1 when none has.
int closestChoice(const std::vector<ChoiceScore>& scores, bool repose, const PaperCalibration& paper);

// The closest choice and the runner-up (indices into `scores`, -1 where there is none), and
// whether they are level: the same score, as two choices that act only elsewhere give.
struct ClosestChoices {
  int best = -1, next = -1;
  bool level = false;
};
ClosestChoices closestChoices(const std::vector<ChoiceScore>& scores, bool repose, const PaperCalibration& paper);

}  // namespace regolith::analysis
