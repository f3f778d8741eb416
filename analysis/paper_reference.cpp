#include "analysis/paper_reference.hpp"

#include <cmath>
#include <filesystem>
#include <string_view>

#include "analysis/study_data.hpp"
#include "tables/table_diff.hpp"

#ifndef REGOLITH_REFERENCE_DIR
#define REGOLITH_REFERENCE_DIR "data/paper"
#endif

namespace fs = std::filesystem;

namespace regolith::analysis {

double PaperCalibration::frictionAngle(const std::string& environment) const {
  return environment == "lunar" ? phi_lunar_deg : phi_terrestrial_deg;
}

double PaperCalibration::cohesion(const std::string& environment) const {
  return environment == "lunar" ? cohesion_lunar_kPa : cohesion_terrestrial_kPa;
}

std::string referenceDir(const std::string& reference_dir) {
  return fs::path(reference_dir.empty() ? REGOLITH_REFERENCE_DIR : reference_dir)
      .lexically_normal()
      .string();
}

PaperCalibration readPaperCalibration(const std::string& reference_dir) {
  PaperCalibration p;
  const fs::path file = fs::path(referenceDir(reference_dir)) / "paper_calibration.csv";
  if (!fs::exists(file)) return p;
  // Columns: test, environment, quantity, value, unit, note.
  for (const auto& row : tables::readCsv(file.string()).rows) {
    if (row.size() < 4) continue;
    const double v = toNumber(row[3]);
    if (!std::isfinite(v)) continue;  // e.g. "none significant"
    const std::string& test = row[0];
    const bool lunar = row[1] == "lunar";
    const std::string& quantity = row[2];
    if (test == "biaxial" && quantity == "peak friction angle")
      (lunar ? p.phi_lunar_deg : p.phi_terrestrial_deg) = v;
    if (test == "biaxial" && quantity == "cohesion")
      (lunar ? p.cohesion_lunar_kPa : p.cohesion_terrestrial_kPa) = v;
    constexpr std::string_view at = "angle of repose at xi = ";
    if (test == "repose" && quantity.starts_with(at)) {
      p.repose_deg = v;
      p.repose_damping = toNumber(quantity.substr(at.size()));
    }
  }
  return p;
}

std::map<std::string, tables::Envelope> paperEnvelopes(const std::string& reference_dir) {
  const PaperCalibration p = readPaperCalibration(reference_dir);
  std::map<std::string, tables::Envelope> out;
  for (const char* env : {"terrestrial", "lunar"}) out[env] = {p.frictionAngle(env), p.cohesion(env)};
  return out;
}

}  // namespace regolith::analysis
