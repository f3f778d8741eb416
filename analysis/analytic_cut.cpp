#include "analysis/analytic_cut.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "analysis/paper_reference.hpp"
#include "analysis/study_data.hpp"
#include "tables/table_diff.hpp"

#ifndef REGOLITH_CALIBRATION_ENVELOPE
#define REGOLITH_CALIBRATION_ENVELOPE "data/records/biaxial/mohr_coulomb.csv"
#endif

namespace fs = std::filesystem;

namespace regolith::analysis {

std::map<std::string, Envelope> projectEnvelopes(std::string* source) {
  std::map<std::string, Envelope> out;
  const fs::path file = REGOLITH_CALIBRATION_ENVELOPE;
  if (source) *source = file.filename().string();
  if (!fs::exists(file)) return out;
  const Columns c = readColumns(file.string());
  const tables::CsvTable t = tables::readCsv(file.string());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double coh = c.at("cohesion_kPa")[i];
    out[t.rows[i][0]] = coh > 0 ? Envelope{c.at("friction_angle_deg")[i], coh}
                                : Envelope{c.at("friction_angle_c0_deg")[i], 0.0};
  }
  return out;
}

std::map<std::string, Envelope> paperEnvelopes(const std::string& reference_dir) {
  const PaperCalibration p = readPaperCalibration(reference_dir);
  std::map<std::string, Envelope> out;
  for (const char* env : {"terrestrial", "lunar"}) out[env] = {p.frictionAngle(env), p.cohesion(env)};
  return out;
}

EarthmovingForce predictedCut(const Envelope& e, double rho, double g_factor, double void_ratio, double depth,
                              double attack_deg, double blade_mu) {
  return earthmovingForce({.unit_weight = rho * 9.8 * g_factor / (1.0 + void_ratio),
                           .depth = depth,
                           .rake_deg = 90.0 - attack_deg,
                           .blade_friction_deg = std::atan(blade_mu) * 180.0 / std::numbers::pi,
                           .friction_deg = e.phi_deg,
                           .cohesion = 1e3 * e.c_kPa});
}

}  // namespace regolith::analysis
