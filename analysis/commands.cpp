#include "analysis/commands.hpp"

#include <string>

#include <CLI/CLI.hpp>

#include "analysis/excavator.hpp"
#include "analysis/figures.hpp"
#include "analysis/ladder.hpp"
#include "analysis/peer_report.hpp"
#include "analysis/render.hpp"
#include "analysis/report.hpp"
#include "tables/table_diff.hpp"

namespace regolith::analysis {

struct AnalysisCommands {
  CLI::App* render = nullptr;
  std::string snapshot, out, field = "displacement", size, range;
  int bands = -1;
  double contour = -1;
  std::string title;

  CLI::App* figures = nullptr;
  std::string figures_dir, figures_out, figures_only;
  bool no_fields = false;

  CLI::App* report = nullptr;
  std::string report_dir, reference;

  CLI::App* excavator = nullptr;
  std::string excavator_dir;
  ExcavatorOptions excavator_options;

  CLI::App* ladder = nullptr;
  std::vector<std::string> ladder_dirs;
  std::string ladder_out, ladder_reference;

  CLI::App* peer_report = nullptr;
  std::string peer_dir, peer_out;

  CLI::App* diff = nullptr;
  std::string diff_reference, diff_candidate;
  tables::DiffOptions diff_options;
};

std::shared_ptr<AnalysisCommands> addAnalysisCommands(CLI::App& app) {
  auto c = std::make_shared<AnalysisCommands>();
  c->render = app.add_subcommand(
      "render",
      "Draw a snapshot's field map to PNG, off-screen (starts its own Xvfb with no display)");
  c->render->add_option("SNAPSHOT", c->snapshot, "particles_NNN.vtp or maps_NNN.vti of a run")
      ->required()
      ->check(CLI::ExistingFile);
  c->render->add_option("--field", c->field, "displacement | velocity | void_ratio | coordination")
      ->capture_default_str()
      ->check(CLI::IsMember({"displacement", "velocity", "void_ratio", "coordination"}));
  c->render->add_option("--out", c->out, "PNG file to write")->required();
  c->render->add_option("--size", c->size, "image size WxH (default 1400x560)");
  c->render->add_option(
      "--range", c->range,
      "colour range MIN:MAX (default: velocity 0:1, void ratio 0.1:0.4, else 0:max)");
  c->render
      ->add_option("--bands", c->bands,
                   "colour bands, 0 for a smooth map (default: 5 for velocity, as in the "
                   "paper's Fig. 12; else 0)")
      ->check(CLI::Range(0, 64));
  c->render->add_option("--contour", c->contour,
                        "void_ratio: also draw the line e = VALUE (the paper draws 0.21)");
  c->render->add_option("--title", c->title,
                        "title (default: run, gravity, environment, blade "
                        "displacement from the files)");

  c->figures = app.add_subcommand(
      "figures",
      "Draw a study's figures (PNG, VTK charts; field maps for cutting; biaxial and repose "
      "calibration plots) into DIR/figures");
  c->figures->add_option("DIR", c->figures_dir, "study folder (OUT/<study name>)")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->figures->add_option("--out", c->figures_out, "folder for the PNG files (default DIR/figures)");
  c->figures->add_flag("--no-fields", c->no_fields, "skip the tiled field maps (Figs. 10-12)");
  c->figures->add_option("--only", c->figures_only,
                         "draw only the runs matching this filter, as for run: run-id prefixes or "
                         "column=value (gravity=5,repose.damping_ratio=0.4)");

  c->report = app.add_subcommand("report",
                                 "Write DIR/report.md and DIR/report.html: tables, figures, and "
                                 "the paper's values beside ours");
  c->report->add_option("DIR", c->report_dir, "study folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->report->add_option(
      "--reference", c->reference,
      "folder of the paper's values (default: the checkout's data/paper)");

  auto& x = c->excavator_options;
  c->excavator = app.add_subcommand(
      "excavator",
      "The smallest machine that cuts this study's ground, by the DEM and the earthmoving equation; a given machine's margin");
  c->excavator->add_option("DIR", c->excavator_dir, "cutting study folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->excavator->add_option("--mass", x.mass, "a given machine's mass, kg (its margin and deepest cut)")
      ->check(CLI::PositiveNumber);
  c->excavator->add_option("--safety-factor", x.safety, "demand = factor x peak resistance x width")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  c->excavator
      ->add_option("--traction-coefficient", x.mu,
                   "traction coefficient mu (drawbar pull / weight)")
      ->required()
      ->check(CLI::PositiveNumber);
  c->excavator->add_option("--blade-width", x.width, "blade width, m")
      ->required()
      ->check(CLI::PositiveNumber);
  c->excavator->add_option("--out", x.out_dir, "folder for excavator.csv/.txt/.png (default DIR)");
  c->excavator->add_option("--only", x.only,
                           "the runs to read, as for run (e.g. cutting.attack_angle=0): a study that sweeps more "
                           "than gravity, environment, seed and depth must pick one value of each other axis");

  c->ladder = app.add_subcommand(
      "ladder", "Set one cutting experiment at several disk sizes side by side (a resolution ladder): OUT/ladder.md, .csv, .png");
  c->ladder->add_option("DIR", c->ladder_dirs, "cutting study folders, one per disk size")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->ladder->add_option("--out", c->ladder_out, "folder for ladder.md, ladder.csv and ladder.png (default: the first DIR's parent)");
  c->ladder->add_option("--reference", c->ladder_reference,
                        "folder of the paper's values (default: the checkout's data/paper)");

  c->peer_report = app.add_subcommand(
      "peer-report", "Set regolith's and LAMMPS's cuts of the same ground side by side (make peer-cutting)");
  c->peer_report->add_option("DIR", c->peer_dir, "folder with cases.csv and the cuts it lists")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->peer_report->add_option("--out", c->peer_out, "folder for the tables, figure and peer_cutting.md (default DIR)");

  c->diff = app.add_subcommand("diff", "Compare two summary tables within tolerances (exit 1 on differences)");
  c->diff->add_option("REFERENCE", c->diff_reference, "reference CSV")->required();
  c->diff->add_option("CANDIDATE", c->diff_candidate, "candidate CSV")->required();
  c->diff->add_option("--rtol", c->diff_options.rtol, "relative tolerance")->capture_default_str();
  c->diff->add_option("--atol", c->diff_options.atol, "absolute tolerance")->capture_default_str();
  c->diff->add_option("--columns", c->diff_options.columns, "compare only these columns")->delimiter(',');
  return c;
}

int runAnalysisCommand(const AnalysisCommands& c) {
  if (*c.render) {
    RenderOptions o;
    o.field = parseField(c.field);
    if (!c.size.empty()) parseSize(c.size, o.width, o.height);
    if (!c.range.empty()) {
      parseRange(c.range, o.lo, o.hi);
      o.has_range = true;
    }
    o.bands = c.bands;
    if (c.contour >= 0) {
      o.contour = true;
      o.contour_value = c.contour;
    }
    o.title = c.title;
    return runRender(c.snapshot, c.out, o);
  }
  if (*c.figures) {
    FigureOptions o;
    o.fields = !c.no_fields;
    o.only = c.figures_only;
    return runFigures(c.figures_dir, c.figures_out, o);
  }
  if (*c.report) {
    ReportOptions o;
    o.reference_dir = c.reference;
    return runReport(c.report_dir, o);
  }
  if (*c.excavator) return runExcavator(c.excavator_dir, c.excavator_options);
  if (*c.ladder) return runLadder(c.ladder_dirs, c.ladder_out, c.ladder_reference);
  if (*c.diff) return tables::runDiff(c.diff_reference, c.diff_candidate, c.diff_options);
  if (*c.peer_report) {
    writePeerReport(c.peer_dir, c.peer_out.empty() ? c.peer_dir : c.peer_out);
    return 0;
  }
  return -1;
}

}  // namespace regolith::analysis
