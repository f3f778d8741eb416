// The report (Markdown and HTML with inline images, the paper's values beside ours) and the
// excavator check's physics, on the synthetic study.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "analysis/excavator.hpp"
#include "analysis/figures.hpp"
#include "analysis/report.hpp"
#include "analysis/scenario_views.hpp"
#include "analysis/study_data.hpp"
#include "tables/analytic_cut.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"
#include "tests/analysis/fixture.hpp"

namespace fs = std::filesystem;
using namespace regolith::tables;
using namespace regolith::analysis;
namespace fixture = regolith::fixture;

namespace {
std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST(Report, RankineMatchesTheProceduresBand) {
  // docs/procedures.md §5: z = 0.07 m, gamma(1 g) = 20.9 kN/m^3.
  EXPECT_NEAR(rankinePassive(20.9e3, 0.07, 38.8, 0), 223, 1.0);
  EXPECT_NEAR(rankinePassive(20.9e3 / 6, 0.07, 38.8, 0), 37, 0.5);
  EXPECT_NEAR(rankinePassive(20.9e3, 0.07, 42.6, 200), 330, 1.5);
  EXPECT_NEAR(rankinePassive(5 * 20.9e3, 0.07, 42.6, 200), 1393, 3);
}

TEST(Report, Base64AndDifferences) {
  EXPECT_EQ(base64("Man"), "TWFu");
  EXPECT_EQ(base64("Ma"), "TWE=");
  EXPECT_EQ(base64("M"), "TQ==");
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(percentDifference(21, 20), "+5.0 %");
  EXPECT_EQ(percentDifference(19, 20), "-5.0 %");
  EXPECT_EQ(percentDifference(1, 0), "-");
}

TEST(Report, RunsTableNamesEachSweptAxisAboveItsValues) {
  StudyData s;
  s.summary.header = {"run_id", "peak_deviator_kPa"};
  s.extra_axes = {"biaxial.confining_kPa", "material.rolling_kappa", "material.stiffness_is"};
  StudyRun r;
  r.id = "a1";
  r.environment = "terrestrial";
  r.seed = "2";
  r.gravity = 1;
  r.summary = {{"biaxial.confining_kPa", "10"}, {"material.rolling_kappa", "0.5"},
               {"material.stiffness_is", "per_ball"}, {"peak_deviator_kPa", "43.5"}};
  s.runs = {r};
  const auto t = runsTable(s);
  ASSERT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(t.header.size(), t.rows[0].size());
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    if (r.summary.count(t.header[c])) {
      EXPECT_EQ(t.rows[0][c], r.summary.at(t.header[c])) << t.header[c];
    }
  }
  EXPECT_EQ(t.header[4], "biaxial.confining_kPa");
  EXPECT_EQ(t.header[6], "material.stiffness_is");
}

// The analysis's scenario table: one view per scenario the runner has, each with its figures and
// report parts; only the biaxial sample is held without gravity; repose and biaxial are what the
// calibration holds against the paper; a scenario the table does not know gets the cutting
// figures tried and a plain report.
TEST(ScenarioViews, EachScenarioHasItsFiguresAndReportParts) {
  std::set<std::string> names;
  for (const ScenarioView& v : scenarioViews()) {
    names.insert(v.name);
    EXPECT_TRUE(static_cast<bool>(v.figures)) << v.name;
    EXPECT_FALSE(v.runs_note.empty()) << v.name;
    EXPECT_EQ(v.feels_gravity, v.name != "biaxial") << v.name;
    EXPECT_EQ(&scenarioView(v.name), &v);
  }
  EXPECT_EQ(names, (std::set<std::string>{"consolidation", "cutting", "repose", "biaxial"}));
  EXPECT_EQ(scenarioView("repose").calibrates, Calibrates::repose_angle);
  EXPECT_EQ(scenarioView("biaxial").calibrates, Calibrates::biaxial_strength);
  EXPECT_EQ(scenarioView("cutting").calibrates, Calibrates::nothing);
  EXPECT_TRUE(static_cast<bool>(scenarioView("cutting").sections));
  EXPECT_TRUE(static_cast<bool>(scenarioView("cutting").setup));
  EXPECT_FALSE(static_cast<bool>(scenarioView("consolidation").sections));
  EXPECT_EQ(findScenarioView("digging"), nullptr);
  const ScenarioView& unknown = scenarioView("digging");
  EXPECT_TRUE(unknown.feels_gravity);
  EXPECT_FALSE(static_cast<bool>(unknown.sections));
  EXPECT_FALSE(static_cast<bool>(unknown.setup));
}

TEST(Report, BiaxialStudyClaimsNoGravity) {
  // The biaxial sample is held by its walls; its records carry the default gravity of 1.
  const std::string out = fixture::freshDir("report-biaxial-gravity");
  ReportOptions o;
  o.draw_missing_figures = false;
  const std::string biaxial = fixture::writeBiaxialStudy(out, false);
  ASSERT_EQ(runReport(biaxial, o), 0);
  const std::string md = slurp(biaxial + "/report.md");
  EXPECT_NE(md.find("runs: no gravity (the walls hold the sample) x environment"), std::string::npos) << md;
  EXPECT_EQ(md.find("multiples of 9.8"), std::string::npos) << md;
  EXPECT_NE(md.find("| run | environment | seed | biaxial.confining_kPa | sigma_3 (kPa) |"), std::string::npos)
      << md;
  fs::remove_all(out);

  const std::string repose = fixture::writeReposeStudy(out, {0.4});
  ASSERT_EQ(runReport(repose, o), 0);
  const std::string rmd = slurp(repose + "/report.md");
  EXPECT_NE(rmd.find("runs: gravity 1/6, 1 (multiples of 9.8 m/s^2) x environment"), std::string::npos) << rmd;
  EXPECT_NE(rmd.find("| run | environment | g | seed |"), std::string::npos) << rmd;
  fs::remove_all(out);
}

TEST(Report, TheCohesionlessEnvelopeIsNamedWhereTheTableHasIt) {
  const std::string out = fixture::freshDir("report-c0");
  ReportOptions o;
  o.draw_missing_figures = false;
  const std::string dir = fixture::writeBiaxialStudy(out, false);
  ASSERT_EQ(runReport(dir, o), 0);
  const std::string before = slurp(dir + "/report.md");
  EXPECT_NE(before.find("fitted to this study's runs (mohr_coulomb.csv):"), std::string::npos) << before;
  EXPECT_EQ(before.find("(`--reference`)"), std::string::npos);  // the paper's own values
  // A table from 2026-12-17 on has the envelope with c held at 0 as its last column.
  CsvTable t = readCsv(dir + "/mohr_coulomb.csv");
  t.header.push_back("friction_angle_c0_deg");
  for (auto& r : t.rows) r.push_back("40.5");
  fixture::rewriteCsv(dir + "/mohr_coulomb.csv", t);
  ASSERT_EQ(runReport(dir, o), 0);
  const std::string after = slurp(dir + "/report.md");
  EXPECT_NE(after.find("(mohr_coulomb.csv; friction_angle_c0_deg is the envelope with c held at 0"), std::string::npos)
      << after;
  EXPECT_NE(after.find("| friction_angle_c0_deg |"), std::string::npos) << after;
  fs::remove_all(out);
}

TEST(Report, MarkdownAndHtmlHoldTablesFiguresAndThePaper) {
  const std::string out = fixture::freshDir("report");
  const std::string dir = fixture::writeStudy(out);
  FigureOptions fo;
  fo.panel_width = 320;
  fo.panel_height = 220;
  fo.fields = false;  // the render tests cover the maps; keep this one quick
  const auto figures = writeFigures(loadStudy(dir), dir + "/figures", fo);
  ASSERT_GE(figures.size(), 10u);
  // A reference folder like data/paper: Table 2 rows and the set-up.
  const std::string ref = out + "/reference";
  fs::create_directories(ref);
  writeTextAtomically(ref + "/paper_initial_stress.csv",
                      "environment,g_factor,sigma_v_kPa_per_m,sigma_h_kPa_per_m,k0,note\n"
                      "terrestrial,1,20,10,0.5,\nlunar,5,100,40,0.4,\nlunar,2,40,16,0.4,\n");
  writeTextAtomically(
      ref + "/paper_parameters.csv",
      "name,symbol,value,unit,note\ncutting depth,z,0.07,m,\nparticle density,rho,2600,kg/m^3,\n");
  writeTextAtomically(ref + "/paper_calibration.csv",
                      "test,environment,quantity,value,unit,note\nbiaxial,terrestrial,peak "
                      "friction angle,38.8,deg,\n");
  writeTextAtomically(ref + "/paper_cutting.csv",
                      "quantity,gravity,environment,value,unit,where in the paper,note\n"
                      "vdw_share_peak_force,0.1667,,0.214,-,Section 5.1,\n"
                      "terrestrial_apparent_cohesion,,terrestrial,0.86,kPa,Section 5.1,\n");
  ReportOptions o;
  o.reference_dir = ref;
  ASSERT_EQ(runReport(dir, o), 0);
  const std::string md = slurp(dir + "/report.md");
  const std::string html = slurp(dir + "/report.html");
  EXPECT_NE(md.find("# Study `fixture`"), std::string::npos);
  // Another reference than the paper's own is named as such.
  EXPECT_NE(md.find("The values called the paper's below and in the figures are read from `" + ref), std::string::npos)
      << md.substr(0, 1200);
  EXPECT_NE(md.find("```toml"), std::string::npos);  // the manifest
  EXPECT_NE(md.find("## Runs"), std::string::npos);
  EXPECT_EQ(count(md, "| f000000000"), 12);  // one row a run
  EXPECT_NE(md.find("Made by regolith at commit `0123456` (12 runs)."), std::string::npos);
  EXPECT_EQ(md.find("share the physics"), std::string::npos);  // one binary: nothing to warn of
  EXPECT_NE(md.find("## vdW share"), std::string::npos);
  EXPECT_NE(md.find("## Linear fits against gravity"), std::string::npos);
  for (const auto& f : figures)
    EXPECT_NE(md.find("](figures/" + f.name + ")"), std::string::npos) << f.name;
  EXPECT_EQ(count(html, "src=\"data:image/png;base64,iVBORw0KGgo"),
            static_cast<int>(figures.size()));
  // Table 2: sigma_v = 21 g kPa/m in the fixture against 20 at 1 g; no 2 g run, so no row.
  EXPECT_NE(
      md.find("| terrestrial | 1 | 21 / 20 | +5.0 % | 10.5 / 10 | +5.0 % | 0.5 / 0.5 | +0.0 % |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| lunar | 5 | 105 / 100 | +5.0 % |"), std::string::npos);
  EXPECT_EQ(md.find("| lunar | 2 |"), std::string::npos);
  // Set-up: the study's depth beside the paper's.
  EXPECT_NE(md.find("| cutting depth | z | 0.02 | 0.07 | m | x 0.286 |"), std::string::npos);
  EXPECT_NE(md.find("| particle density | rho | 2600 | 2600 | kg/m^3 | same |"), std::string::npos);
  EXPECT_NE(md.find("Rankine"), std::string::npos);
  // The vdW increment by the equation: the DEM's share seed by seed, the equation's under the
  // paper's Table 3 (38.8 deg, c 0; the built-in lunar 42.6 deg, 0.2 kPa) and its Section 5.1
  // reading (c_T 0.86, c_L 1.06 kPa), and the cohesion the paper's 1/6 g share implies.
  EXPECT_NE(md.find("### The vdW increment by the earthmoving equation: which reading of the paper"), std::string::npos);
  EXPECT_NE(md.find("paper, Section 5.1: terrestrial phi 38.8 deg, c 0.86 kPa; lunar phi 42.6 deg, c 1.06 kPa"),
            std::string::npos);
  {
    const StudyData st = loadStudy(dir);
    const StudyRun* t = st.select("terrestrial", 0.1667).front();
    const CutInputs in = cutInputsOf(*t);
    std::vector<double> shares;
    for (const std::string& seed : st.seeds) {
      double pt = NAN, pl = NAN;
      for (const auto& r : st.runs)
        if (r.seed == seed && std::abs(r.gravity - 0.1667) < 1e-9)
          (r.environment == "lunar" ? pl : pt) = r.number("peak_force_N_per_m");
      shares.push_back((pl - pt) / pl);
    }
    const MeanSpread dem = meanSpread(shares);
    const EnvironmentIncrement table3 =
        predictedIncrement({38.8, 0}, {42.6, 0.2}, in.density, 0.1667, in.void_ratio, in.depth, 0, in.blade_mu);
    const EnvironmentIncrement stated =
        predictedIncrement({38.8, 0.86}, {42.6, 1.06}, in.density, 0.1667, in.void_ratio, in.depth, 0, in.blade_mu);
    const auto g3 = [](double v, int sig) { return fmt::format("{:.{}g}", v, sig); };
    const std::string row = fmt::format("| 1/6 | 0 | 0.02 | {} | 2 | {} ± {} |", g3(in.blade_mu, 4), g3(dem.mean, 3),
                                        g3(dem.sd, 2));
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
    EXPECT_NE(md.find(fmt::format(" | {} ({}) | {} ({}) |\n", g3(table3.share, 3), g3(table3.increment, 4),
                                  g3(stated.share, 3), g3(stated.increment, 4))),
              std::string::npos);
    const double c = impliedTerrestrialCohesion({38.8, 0}, {38.8, 0.2}, 0.214, in.density, 0.1667, in.void_ratio,
                                                in.depth, 0, in.blade_mu);
    EXPECT_GT(c, 0.0);
    EXPECT_NE(md.find(fmt::format("| 1/6 | 0 | 0.02 | {} | 0.214 | ", g3(in.blade_mu, 4))), std::string::npos);
    EXPECT_NE(md.find(fmt::format("| {} | {} |", g3(c, 3), g3(dem.mean, 3))), std::string::npos);
  }
  // The curved failure's lower bound beside the planar wedge, with our envelopes: the force and the
  // DEM's peak over it ending each row of the earthmoving table; the increment it predicts in the
  // readings table, right after the wedge's with the same envelopes.
  {
    const auto ours = projectEnvelopes();
    ASSERT_TRUE(ours.count("terrestrial") && ours.count("lunar"));
    const StudyData st = loadStudy(dir);
    const std::vector<const StudyRun*> t = st.select("terrestrial", 0.1667);
    ASSERT_FALSE(t.empty());
    double peak = 0;
    for (const StudyRun* r : t) peak += r->number("peak_force_N_per_m") / static_cast<double>(t.size());
    const EarthmovingForce lb = predictedCutFor(ours.at("terrestrial"), *t.front(), 0.1667, NAN,
                                                FailureSurface::lower_bound);
    ASSERT_TRUE(std::isfinite(lb.horizontal));
    EXPECT_LT(lb.horizontal, predictedCutFor(ours.at("terrestrial"), *t.front(), 0.1667).horizontal);
    const std::string cell = fmt::format("| {:.4g} ({:.4g} + {:.4g}) | {:.3g} |\n", lb.horizontal, lb.weight_part,
                                         lb.cohesion_part, peak / lb.horizontal);
    EXPECT_NE(md.find(cell), std::string::npos) << cell;
    const CutInputs in = cutInputsOf(*t.front());
    const EnvironmentIncrement wedge = predictedIncrement(ours.at("terrestrial"), ours.at("lunar"), in.density, 0.1667,
                                                          in.void_ratio, in.depth, 0, in.blade_mu);
    const EnvironmentIncrement curved =
        predictedIncrement(ours.at("terrestrial"), ours.at("lunar"), in.density, 0.1667, in.void_ratio, in.depth, 0,
                           in.blade_mu, FailureSurface::lower_bound);
    EXPECT_NE(md.find(fmt::format(" | {:.3g} ({:.4g}) | {:.3g} ({:.4g}) | ", wedge.share, wedge.increment,
                                  curved.share, curved.increment)),
              std::string::npos);
  }
  // The moment arm through the cut: the fixture's moment is 4 mm x F_x at every step, so both
  // windows read 4 mm; the curved failure's resultant is d/3 (6.67 mm at 0.02 m) in the
  // cohesionless terrestrial soil and between d/3 and d/2 in the cohesive lunar one.
  {
    EXPECT_NE(md.find("### The moment arm through the cut"), std::string::npos);
    const auto rowOf = [&](const std::string& prefix) {
      const auto at = md.find(prefix);
      return at == std::string::npos ? std::string() : md.substr(at, md.find('\n', at) - at);
    };
    const std::string t = rowOf("| terrestrial | 1/6 | 0 | 0.02 | 2 | 4");
    ASSERT_FALSE(t.empty()) << md;
    EXPECT_TRUE(t.ends_with("| 6.67 |")) << t;
    EXPECT_EQ(count(t, "| 4"), 2) << t;
    const std::string l = rowOf("| lunar | 1/6 | 0 | 0.02 | 2 | 4");
    ASSERT_FALSE(l.empty());
    const double resultant = std::stod(l.substr(l.rfind("| ", l.size() - 3) + 2));
    EXPECT_GT(resultant, 20.0 / 3.0) << l;
    EXPECT_LT(resultant, 10.0) << l;
  }
  // The heap as surcharge: each environment and gravity, both seeds, the fixture's blade.
  EXPECT_NE(md.find("### The heap as surcharge, at the end of the cut"), std::string::npos);
  EXPECT_NE(md.find("| terrestrial | 1/6 | 0 | 0.02 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| lunar | 1 | 0 | 0.02 | 2 |"), std::string::npos);
  {
    // Its row: the wedge and the curved failure, each without and with the heap's q, and the late
    // force over each; the fixture's heap rises, so q adds to both, and the curved force is below the wedge's.
    const auto heap = md.find("### The heap as surcharge, at the end of the cut");
    const auto at = md.find("| terrestrial | 1/6 | 0 | 0.02 | 2 |", heap);
    ASSERT_NE(at, std::string::npos);
    std::vector<std::string> cells;
    std::stringstream row(md.substr(at + 1, md.find('\n', at) - at - 1));
    for (std::string c; std::getline(row, c, '|');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 16u) << md.substr(at, 300);
    const auto value = [&](int i) { return std::stod(cells[i]); };
    EXPECT_GT(value(10), value(8)) << "the wedge with q";
    EXPECT_GT(value(14), value(12)) << "the curved surface with q";
    EXPECT_LT(value(12), value(8)) << "the curved surface below the wedge";
    // (printed to 3 and 4 significant digits: within 0.6 %)
    EXPECT_NEAR(value(13), value(5) / value(12), 6e-3 * value(13)) << "late / curved";
  }
  fs::remove_all(out);
}

TEST(Excavator, TractionAndDepthLaws) {
  EXPECT_DOUBLE_EQ(availableTraction(1000, 0.5, 1.0), 0.5 * 1000 * 9.8);
  EXPECT_NEAR(availableTraction(1000, 0.5, 0.1667), 816.83, 1e-9);
  // F = 100 N/m at 0.02 m, 0.5 m blade: 50 N there; 200 N of traction reach twice as deep.
  EXPECT_NEAR(deepestCutSquareLaw(0.02, 100, 0.5, 200), 0.04, 1e-12);
  EXPECT_TRUE(std::isnan(deepestCutSquareLaw(0.02, 0, 0.5, 200)));
  // Measured at 0.02 and 0.04 m (100 and 300 N/m), blade 1 m: 200 N is half way.
  EXPECT_NEAR(deepestCutFromDepths({0.04, 0.02}, {300, 100}, 1.0, 200), 0.03, 1e-12);
  // Beyond the deepest measured: square law from it.
  EXPECT_NEAR(deepestCutFromDepths({0.02, 0.04}, {100, 300}, 1.0, 1200), 0.08, 1e-12);
  // Shallower than the shallowest: square law down from it.
  EXPECT_NEAR(deepestCutFromDepths({0.02, 0.04}, {100, 300}, 1.0, 25), 0.01, 1e-12);
  // 408.3 N of demand at 1/6 g with mu 0.5: 500 kg.
  EXPECT_NEAR(smallestMass(0.5 * 500 * 9.8 * 0.1667, 0.5, 0.1667), 500.0, 1e-9);
}

TEST(Excavator, CommandWritesTableAndPlot) {
  const std::string out = fixture::freshDir("excavator");
  const std::string dir = fixture::writeStudy(out);
  ExcavatorOptions o;
  o.mass = 20;
  o.mu = 0.5;
  o.width = 0.5;
  o.out_dir = out + "/exc";
  testing::internal::CaptureStdout();
  ASSERT_EQ(runExcavator(dir, o), 0);
  const std::string text = testing::internal::GetCapturedStdout();
  EXPECT_NE(text.find("Assumptions:"), std::string::npos);
  EXPECT_NE(text.find("can cut"), std::string::npos);
  EXPECT_NE(text.find("stalls"),
            std::string::npos);  // 20 kg at 1/6 g: 16 N of traction against ~29 N (lunar)
  const CsvTable t = readCsv(o.out_dir + "/excavator.csv");
  EXPECT_EQ(t.rows.size(), 6u);
  const Columns c = readColumns(o.out_dir + "/excavator.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_NEAR(c.at("traction_N")[i], 0.5 * 20 * 9.8 * c.at("gravity")[i], 1e-9);
    EXPECT_NEAR(c.at("margin_N")[i], c.at("traction_N")[i] - c.at("demand_N")[i], 1e-9);
    EXPECT_NEAR(c.at("demand_N")[i], 0.5 * c.at("peak_force_N_per_m")[i], 1e-9);
    // Square law: width * F0 * (z / z0)^2 = T at the deepest cut.
    const double z = c.at("deepest_cut_m")[i], z0 = c.at("depth_m")[i];
    EXPECT_NEAR(c.at("demand_N")[i] * (z / z0) * (z / z0), c.at("traction_N")[i], 1e-6);
  }
  EXPECT_TRUE(fs::exists(o.out_dir + "/excavator.png"));
  EXPECT_THROW(runExcavator(out + "/nowhere", o), std::runtime_error);

  // No machine given, a safety factor of 1.5: the smallest mass, by the DEM and the equation.
  o.mass = 0;
  o.safety = 1.5;
  testing::internal::CaptureStdout();
  ASSERT_EQ(runExcavator(dir, o), 0);
  testing::internal::GetCapturedStdout();
  const Columns m = readColumns(o.out_dir + "/excavator.csv");
  for (std::size_t i = 0; i < m.at("gravity").size(); ++i) {
    const double g = m.at("gravity")[i];
    EXPECT_NEAR(m.at("demand_N")[i], 1.5 * 0.5 * m.at("peak_force_N_per_m")[i], 1e-9);
    EXPECT_NEAR(m.at("min_mass_kg")[i], m.at("demand_N")[i] / (0.5 * 9.8 * g), 1e-9);
    EXPECT_NEAR(m.at("min_mass_analytic_kg")[i], 1.5 * 0.5 * m.at("analytic_force_N_per_m")[i] / (0.5 * 9.8 * g),
                1e-9);
    EXPECT_GT(m.at("analytic_force_N_per_m")[i], 0.0);
    // The fixture's blade is vertical: the curved surface's lower bound is there, below the wedge,
    // and sizes its own machine the same way.
    EXPECT_GT(m.at("lower_bound_force_N_per_m")[i], 0.0);
    EXPECT_LT(m.at("lower_bound_force_N_per_m")[i], m.at("analytic_force_N_per_m")[i]);
    EXPECT_NEAR(m.at("min_mass_lower_bound_kg")[i],
                1.5 * 0.5 * m.at("lower_bound_force_N_per_m")[i] / (0.5 * 9.8 * g), 1e-9);
    EXPECT_TRUE(std::isnan(m.at("traction_N")[i])) << "no machine, no traction";
  }
  EXPECT_THROW(runExcavator(dir, ExcavatorOptions{.mass = 0, .mu = 0.5, .width = 0.5, .safety = 0.5}),
               std::invalid_argument);

  // A study that also sweeps the blade's angle: its angles would be pooled as if they were
  // seeds, so the check refuses, naming the axis, until --only picks one.
  CsvTable sum = readCsv(dir + "/summary.csv");
  sum.header.insert(sum.header.begin() + 5, "cutting.attack_angle");
  for (std::size_t i = 0; i < sum.rows.size(); ++i) sum.rows[i].insert(sum.rows[i].begin() + 5, i % 2 ? "15" : "0");
  fixture::rewriteCsv(dir + "/summary.csv", sum);
  try {
    testing::internal::CaptureStdout();
    runExcavator(dir, o);
    testing::internal::GetCapturedStdout();
    FAIL() << "angles pooled";
  } catch (const std::runtime_error& e) {
    testing::internal::GetCapturedStdout();
    EXPECT_NE(std::string(e.what()).find("--only cutting.attack_angle=0"), std::string::npos) << e.what();
  }
  o.only = "cutting.attack_angle=0";
  testing::internal::CaptureStdout();
  ASSERT_EQ(runExcavator(dir, o), 0);
  testing::internal::GetCapturedStdout();
  fs::remove_all(out);
}

TEST(Report, SaysWhenRunsOfSeveralBinariesShareATable) {
  const std::string out = fixture::freshDir("report-binaries");
  const std::string dir = fixture::writeReposeStudy(out, {0.4});
  ASSERT_EQ(runReport(dir, ReportOptions{}), 0);
  const std::string md = slurp(dir + "/report.md");
  EXPECT_NE(md.find("Made by regolith at commit `0123456` (2 runs), `fedcba9` (2 runs). Run ids leave out "
                    "the code version"),
            std::string::npos)
      << md.substr(0, 800);
  fs::remove_all(out);
}

TEST(Report, ARunWhoseFaceStoodIsNamedAndGivesNoAngle) {
  // An older record of a stood face carries the fit of its top's edge (4.5 deg at R^2 0.45):
  // its row reads the same as a record with none.
  for (const std::string edge_angle : {"nan", "4.5"}) {
  SCOPED_TRACE(edge_angle);
  const std::string out = fixture::freshDir("report-stood");
  const std::string dir = fixture::writeReposeStudy(out, {0.4}, false, "material.damping_ratio", "lunar");
  fixture::makeFaceStand(dir, "r00000000001", edge_angle);  // 1/6 g, seed 1
  ReportOptions o;
  o.draw_missing_figures = false;
  ASSERT_EQ(runReport(dir, o), 0);
  const std::string md = slurp(dir + "/report.md");
  EXPECT_NE(md.find("| r00000000001 | lunar | 1/6 | 1 | 0.4 | stood | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("**1 of 4 runs formed no slope: the face stood**"), std::string::npos) << md;
  EXPECT_NE(md.find("(r00000000001 (lunar, 1/6 g, seed 1: 1e-06 m))"), std::string::npos) << md;
  // Without a stood run there is no such note.
  const std::string other = fixture::writeReposeStudy(fixture::freshDir("report-stood-none"), {0.4});
  ASSERT_EQ(runReport(other, o), 0);
  EXPECT_EQ(slurp(other + "/report.md").find("formed no slope"), std::string::npos);
  fs::remove_all(out);
  fs::remove_all(fs::path(other).parent_path());
  }
}

TEST(Report, ReposeStudyShowsTheAngleAgainstDampingSeedBySeed) {
  const std::string out = fixture::freshDir("report-damping");
  // 15 deg per unit damping on every seed: +1.50 per 0.1. At 1 g seed 2's last run has not
  // settled, which leaves it two dampings: too few for a slope, so 1 g has no verdict.
  const std::string dir = fixture::writeReposeStudy(out, {0.1, 0.4, 0.7});
  ReportOptions o;
  o.draw_missing_figures = false;
  ASSERT_EQ(runReport(dir, o), 0);
  const std::string md = slurp(dir + "/report.md");
  const auto at = md.find("## Angle against damping, seed by seed");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string section = md.substr(at);
  EXPECT_NE(section.find("### terrestrial, g = 1/6"), std::string::npos) << section;
  EXPECT_NE(section.find("| 1 | 25.8 | 30.3 | 34.8 | 30.3 +/- 4.5 | +1.50 | 1.00 |"), std::string::npos) << section;
  EXPECT_NE(section.find("Mean slope +1.50 +/- 0.00 deg per 0.1 of damping over 2 seeds"), std::string::npos)
      << section;
  EXPECT_NE(section.find("| 2 | 26.0 | 30.5 |  | "), std::string::npos) << section;
  EXPECT_EQ(section.find("over 1 seeds"), std::string::npos) << section;
  fs::remove_all(out);

  // A lunar-only study is not scored against the paper's terrestrial angle.
  const std::string lunar = fixture::writeReposeStudy(out, {0.4}, false, "material.damping_ratio", "lunar");
  ASSERT_EQ(runReport(lunar, o), 0);
  const std::string lmd = slurp(lunar + "/report.md");
  EXPECT_NE(lmd.find("This study has no terrestrial runs."), std::string::npos) << lmd;
  EXPECT_EQ(lmd.find("Closest to the paper"), std::string::npos) << lmd;
  EXPECT_EQ(lmd.find("## Angle against damping"), std::string::npos) << lmd;
  fs::remove_all(out);
}
