#include "tables/analytic_cut.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <boost/math/tools/toms748_solve.hpp>
#include <fmt/format.h>

#include "tables/table_diff.hpp"

#ifndef REGOLITH_CALIBRATION_ENVELOPE
#define REGOLITH_CALIBRATION_ENVELOPE "data/records/biaxial/mohr_coulomb.csv"
#endif

namespace fs = std::filesystem;

namespace regolith::tables {

std::map<std::string, Envelope> envelopesFrom(const std::string& path) {
  const CsvTable t = readCsv(path);
  const auto column = [&](const char* name) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    if (it == t.header.end()) throw std::runtime_error(fmt::format("{}:1: no column {}", path, name));
    return static_cast<std::size_t>(it - t.header.begin());
  };
  const std::size_t env = column("environment"), phi = column("friction_angle_deg"), c = column("cohesion_kPa"),
                    phi0 = column("friction_angle_c0_deg");
  std::map<std::string, Envelope> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto number = [&](std::size_t k) {
      try {
        return std::stod(t.rows[i].at(k));
      } catch (const std::exception&) {
        throw std::runtime_error(fmt::format("{}:{}: {} is not a number", path, i + 2, t.header[k]));
      }
    };
    const double coh = number(c);
    out[t.rows[i].at(env)] = coh > 0 ? Envelope{number(phi), coh} : Envelope{number(phi0), 0.0};
  }
  return out;
}

std::map<std::string, Envelope> projectEnvelopes(std::string* source) {
  const fs::path file = REGOLITH_CALIBRATION_ENVELOPE;
  if (source) *source = file.filename().string();
  if (!fs::exists(file)) return {};
  return envelopesFrom(file.string());
}

namespace {

// The bulk unit weight of a ground of solid density rho and void ratio e, N/m^3.
double unitWeight(double rho, double g_factor, double void_ratio) { return rho * 9.8 * g_factor / (1.0 + void_ratio); }

// A cutting run's blade and ground as the equation's inputs.
EarthmovingInputs cutInputs(const Envelope& e, double rho, double g_factor, double void_ratio, double depth,
                            double attack_deg, double blade_mu, double surcharge) {
  return {.unit_weight = unitWeight(rho, g_factor, void_ratio),
          .depth = depth,
          .rake_deg = 90.0 - attack_deg,  // a positive attack angle leans the top back
          .blade_friction_deg = std::atan(blade_mu) * 180.0 / std::numbers::pi,
          .friction_deg = e.phi_deg,
          .cohesion = 1e3 * e.c_kPa,
          .surcharge = surcharge};
}

}  // namespace

EarthmovingForce predictedCut(const Envelope& e, double rho, double g_factor, double void_ratio, double depth,
                              double attack_deg, double blade_mu, double surcharge, FailureSurface surface) {
  const EarthmovingInputs in = cutInputs(e, rho, g_factor, void_ratio, depth, attack_deg, blade_mu, surcharge);
  return surface == FailureSurface::lower_bound ? lowerBoundCut(in) : earthmovingForce(in);
}

EnvironmentIncrement predictedIncrement(const Envelope& terrestrial, const Envelope& lunar, double rho,
                                        double g_factor, double void_ratio, double depth, double attack_deg,
                                        double blade_mu, FailureSurface surface) {
  EnvironmentIncrement out;
  out.terrestrial =
      predictedCut(terrestrial, rho, g_factor, void_ratio, depth, attack_deg, blade_mu, 0.0, surface).horizontal;
  out.lunar = predictedCut(lunar, rho, g_factor, void_ratio, depth, attack_deg, blade_mu, 0.0, surface).horizontal;
  out.increment = out.lunar - out.terrestrial;
  out.share = out.increment / out.lunar;
  return out;
}

double impliedTerrestrialCohesion(const Envelope& terrestrial, const Envelope& lunar, double share, double rho,
                                  double g_factor, double void_ratio, double depth, double attack_deg,
                                  double blade_mu) {
  const double added = lunar.c_kPa - terrestrial.c_kPa;
  const auto gap = [&](double c) {
    return predictedIncrement({terrestrial.phi_deg, c}, {lunar.phi_deg, c + added}, rho, g_factor, void_ratio, depth,
                              attack_deg, blade_mu)
               .share -
           share;
  };
  constexpr double kMax = 100.0;
  const double at0 = gap(0.0), atMax = gap(kMax);
  if (!std::isfinite(share) || at0 * atMax > 0) return std::numeric_limits<double>::quiet_NaN();
  if (at0 == 0) return 0.0;
  std::uintmax_t iterations = 100;
  const auto [lo, hi] = boost::math::tools::toms748_solve(gap, 0.0, kMax, at0, atMax,
                                                          boost::math::tools::eps_tolerance<double>(40), iterations);
  return 0.5 * (lo + hi);
}

HeapCut predictedCutWithHeap(const Envelope& e, double rho, double g_factor, double void_ratio, double depth,
                             double attack_deg, double blade_mu, double tip_x, const std::vector<double>& heap_x,
                             const std::vector<double>& heap_rise, FailureSurface surface) {
  if (heap_x.size() != heap_rise.size()) throw std::invalid_argument("predictedCutWithHeap: x and rise differ in length");
  const double gamma = unitWeight(rho, g_factor, void_ratio), deg = std::numbers::pi / 180.0;
  HeapCut h;
  h.force = predictedCut(e, rho, g_factor, void_ratio, depth, attack_deg, blade_mu, 0.0, surface);
  h.from_x = tip_x - depth * std::tan(attack_deg * deg);
  // The curved surface's reach is its field's geometry alone.
  const double reach = surface == FailureSurface::lower_bound
                           ? lowerBoundSurfaceReach(cutInputs(e, rho, g_factor, void_ratio, depth, attack_deg, blade_mu, 0.0))
                           : 0.0;
  if (std::isnan(reach)) {
    h.to_x = h.mean_rise = h.q = std::numeric_limits<double>::quiet_NaN();
    return h;
  }
  // On the plane, q moves b, b moves the span q is taken over: iterate until the span stops
  // moving (in practice a few steps; the span's end moves less than a micrometre at the last).
  for (h.iterations = 1; h.iterations <= 50; ++h.iterations) {
    const double to = surface == FailureSurface::lower_bound
                          ? h.from_x + reach
                          : tip_x + depth / std::tan(h.force.failure_angle_deg * deg);
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < heap_x.size(); ++i)
      if (heap_x[i] >= h.from_x && heap_x[i] <= to) {
        sum += std::max(0.0, heap_rise[i]);
        ++n;
      }
    const double moved = std::abs(to - h.to_x);
    h.to_x = to;
    h.mean_rise = n ? sum / n : 0.0;
    h.q = gamma * h.mean_rise;
    h.force = predictedCut(e, rho, g_factor, void_ratio, depth, attack_deg, blade_mu, h.q, surface);
    if (moved < 1e-6) break;
  }
  return h;
}

}  // namespace regolith::tables
