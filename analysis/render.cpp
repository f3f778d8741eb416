#include "analysis/render.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellDataToPointData.h>
#include <vtkContourFilter.h>
#include <vtkDataArray.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyLine.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <nlohmann/json.hpp>

#include "analysis/colormap.hpp"
#include "analysis/headless.hpp"

namespace fs = std::filesystem;

namespace regolith::analysis {

Field parseField(const std::string& name) {
  if (name == "displacement") return Field::displacement;
  if (name == "velocity") return Field::velocity;
  if (name == "void_ratio") return Field::void_ratio;
  if (name == "coordination") return Field::coordination;
  throw std::invalid_argument("unknown field '" + name +
                              "' (displacement | velocity | void_ratio | coordination)");
}

std::string fieldName(Field f) {
  switch (f) {
    case Field::displacement:
      return "displacement";
    case Field::velocity:
      return "velocity";
    case Field::void_ratio:
      return "void_ratio";
    case Field::coordination:
      return "coordination";
  }
  return "";
}

void parseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find_first_of("xX");
  try {
    if (x == std::string::npos) throw std::invalid_argument("");
    std::size_t a = 0, b = 0;
    const int w = std::stoi(text.substr(0, x), &a);
    const int h = std::stoi(text.substr(x + 1), &b);
    if (a != x || b != text.size() - x - 1 || w < 16 || h < 16 || w > 8192 || h > 8192)
      throw std::invalid_argument("");
    width = w;
    height = h;
  } catch (const std::exception&) {
    throw std::invalid_argument("--size '" + text + "': expected WxH, 16..8192 pixels each");
  }
}

void parseRange(const std::string& text, double& lo, double& hi) {
  const auto c = text.find(':');
  try {
    if (c == std::string::npos) throw std::invalid_argument("");
    std::size_t a = 0, b = 0;
    const double l = std::stod(text.substr(0, c), &a);
    const double h = std::stod(text.substr(c + 1), &b);
    if (a != c || b != text.size() - c - 1 || !(h > l)) throw std::invalid_argument("");
    lo = l;
    hi = h;
  } catch (const std::exception&) {
    throw std::invalid_argument("--range '" + text + "': expected MIN:MAX with MIN < MAX");
  }
}

SnapshotFiles locateSnapshot(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such file");
  SnapshotFiles f;
  const fs::path p(path);
  const std::string name = p.filename().string();
  auto sibling = [&](const std::string& from, const std::string& to, const std::string& ext) {
    std::string n = p.stem().string();
    if (n.rfind(from, 0) != 0) return std::string();
    const fs::path s = p.parent_path() / (to + n.substr(from.size()) + ext);
    return fs::exists(s) ? s.string() : std::string();
  };
  if (p.extension() == ".vtp") {
    f.particles = path;
    f.maps = sibling("particles_", "maps_", ".vti");
  } else if (p.extension() == ".vti") {
    f.maps = path;
    f.particles = sibling("maps_", "particles_", ".vtp");
  } else {
    throw std::runtime_error(path + ": expected a particles_NNN.vtp or maps_NNN.vti snapshot");
  }
  const fs::path run_json = p.parent_path().parent_path() / "run.json";
  if (fs::exists(run_json)) {
    try {
      std::ifstream in(run_json);
      const auto j = nlohmann::json::parse(in);
      f.run_id = j.value("run_id", "");
      if (j.contains("swept")) {
        f.gravity = j["swept"].value("gravity", "");
        f.environment = j["swept"].value("environment", "");
      }
    } catch (const std::exception& e) {
      spdlog::warn("{}: {}", run_json.string(), e.what());
    }
  }
  return f;
}

namespace {

struct Scene {
  vtkSmartPointer<vtkPolyData> particles;  // with a "value" point array
  vtkSmartPointer<vtkImageData> maps;      // with a "value" cell array
  double blade_displacement = std::numeric_limits<double>::quiet_NaN();
  double blade[4] = {0, 0, 0, 0};
  bool has_blade = false;
  double length = 0, ground = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // what to frame
};

double fieldValue(vtkFieldData* fd, const char* name, int component = 0) {
  if (fd == nullptr) return std::numeric_limits<double>::quiet_NaN();
  vtkDataArray* a = fd->GetArray(name);
  if (a == nullptr || a->GetNumberOfTuples() < 1 || component >= a->GetNumberOfComponents())
    return std::numeric_limits<double>::quiet_NaN();
  return a->GetComponent(0, component);
}

vtkSmartPointer<vtkPolyData> readParticles(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> r;
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error(path + ": not a VTK PolyData file");
  r->SetFileName(path.c_str());
  r->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(r->GetOutput());
  if (out->GetPointData()->GetArray("radius") == nullptr)
    throw std::runtime_error(path + ": no 'radius' point array (not a regolith snapshot?)");
  return out;
}

vtkSmartPointer<vtkImageData> readMaps(const std::string& path) {
  vtkNew<vtkXMLImageDataReader> r;
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error(path + ": not a VTK ImageData file");
  r->SetFileName(path.c_str());
  r->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(r->GetOutput());
  if (out->GetCellData()->GetArray("void_ratio") == nullptr)
    throw std::runtime_error(path + ": no 'void_ratio' cell array");
  return out;
}

// The value drawn for each disk, in the units of the colour bar.
vtkSmartPointer<vtkDoubleArray> particleValues(vtkPolyData* p, Field field,
                                               const std::string& path) {
  const char* name = field == Field::displacement ? "displacement_magnitude"
                     : field == Field::velocity   ? "speed_ratio"
                                                  : "coordination";
  vtkDataArray* src = p->GetPointData()->GetArray(name);
  if (src == nullptr) throw std::runtime_error(fmt::format("{}: no '{}' point array", path, name));
  const double scale = field == Field::displacement ? 1e3 : 1.0;  // m -> mm
  auto v = vtkSmartPointer<vtkDoubleArray>::New();
  v->SetName("value");
  v->SetNumberOfTuples(src->GetNumberOfTuples());
  for (vtkIdType i = 0; i < src->GetNumberOfTuples(); ++i)
    v->SetValue(i, scale * src->GetComponent(i, 0));
  return v;
}

Scene loadScene(const SnapshotFiles& files, Field field) {
  Scene s;
  if (!files.particles.empty()) {
    s.particles = readParticles(files.particles);
    vtkFieldData* fd = s.particles->GetFieldData();
    s.blade_displacement = fieldValue(fd, "blade_displacement");
    for (int k = 0; k < 4; ++k) s.blade[k] = fieldValue(fd, "blade", k);
    s.has_blade = std::isfinite(s.blade[0]) && std::isfinite(s.blade[3]);
    s.length = fieldValue(fd, "bin", 0);
    s.ground = fieldValue(fd, "bin", 1);
    double b[6];
    s.particles->GetBounds(b);
    double rmax = 0;
    if (auto* r = s.particles->GetPointData()->GetArray("radius")) rmax = r->GetRange()[1];
    if (!std::isfinite(s.length) || s.length <= 0) s.length = b[1] + rmax;
    if (!std::isfinite(s.ground) || s.ground <= 0) s.ground = b[3];
    s.x0 = std::min(0.0, b[0] - rmax);
    s.x1 = std::max(s.length, b[1] + rmax);
    s.y0 = std::min(0.0, b[2] - rmax);
    s.y1 = std::max(s.ground, b[3] + rmax);
  }
  if (field == Field::void_ratio) {
    if (files.maps.empty())
      throw std::runtime_error("void_ratio: no maps_NNN.vti beside the snapshot");
    s.maps = readMaps(files.maps);
    if (!std::isfinite(s.blade_displacement))
      s.blade_displacement = fieldValue(s.maps->GetFieldData(), "blade_displacement");
    double b[6];
    s.maps->GetBounds(b);
    if (files.particles.empty()) {
      s.length = b[1];
      s.x0 = b[0];
      s.x1 = b[1];
      s.y0 = b[2];
      s.y1 = b[3];
    }
    vtkDataArray* e = s.maps->GetCellData()->GetArray("void_ratio");
    auto v = vtkSmartPointer<vtkDoubleArray>::New();
    v->DeepCopy(e);
    v->SetName("value");
    s.maps->GetCellData()->AddArray(v);
    s.maps->GetCellData()->SetActiveScalars("value");
  } else {
    if (!s.particles) throw std::runtime_error("this field needs a particles_NNN.vtp snapshot");
    auto v = particleValues(s.particles, field, files.particles);
    s.particles->GetPointData()->AddArray(v);
    s.particles->GetPointData()->SetActiveScalars("value");
  }
  // Room above the ground for the heap; the blade's upper part may leave the frame.
  s.y1 += 0.06 * (s.y1 - s.y0);
  // Room under the floor for the scale bar.
  s.y0 -= 0.07 * (s.y1 - s.y0);
  return s;
}

void valueRange(const Scene& s, Field field, double& lo, double& hi) {
  vtkDataArray* v = field == Field::void_ratio ? s.maps->GetCellData()->GetArray("value")
                                               : s.particles->GetPointData()->GetArray("value");
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i) {
    const double x = v->GetComponent(i, 0);
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (!(hi >= lo)) lo = hi = 0;
}

// The q-quantile of the finite values: colour scales that a few stray disks cannot flatten.
double valueQuantile(const Scene& s, Field field, double q) {
  vtkDataArray* v = field == Field::void_ratio ? s.maps->GetCellData()->GetArray("value")
                                               : s.particles->GetPointData()->GetArray("value");
  std::vector<double> x;
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
    if (std::isfinite(v->GetComponent(i, 0))) x.push_back(v->GetComponent(i, 0));
  if (x.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * (x.size() - 1));
  std::nth_element(x.begin(), x.begin() + k, x.end());
  return x[k];
}

void defaultRange(const Scene& s, Field field, double& lo, double& hi) {
  switch (field) {
    case Field::velocity:
      lo = 0, hi = 1;
      return;  // Fig. 12: bands of v / v_blade
    case Field::void_ratio:
      lo = 0.1, hi = 0.4;
      return;  // the packing's range, NaN above ground
    default:
      break;
  }
  double dlo, dhi;
  valueRange(s, field, dlo, dhi);
  lo = 0;
  hi = dhi > 0 ? dhi : 1;
  if (field == Field::displacement) {
    const double q = valueQuantile(s, field, 0.995);
    if (q > 0 && dhi > 3 * q) hi = q;
  }
}

vtkSmartPointer<vtkActor> polyline(const std::vector<std::array<double, 2>>& pts, double z,
                                   const Rgb& colour, double width) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkPolyLine> line;
  line->GetPointIds()->SetNumberOfIds(static_cast<vtkIdType>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    points->InsertNextPoint(pts[i][0], pts[i][1], z);
    line->GetPointIds()->SetId(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  }
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(line);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(cells);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->LightingOff();
  return actor;
}

// A round length (1, 2 or 5 x 10^k m) near a fifth of the bin.
double scaleBarLength(double length) {
  const double target = 0.2 * (length > 0 ? length : 0.1);
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

std::string barTitle(Field field) {
  switch (field) {
    case Field::displacement:
      return "|u| (mm)";
    case Field::velocity:
      return "|v| / v_blade";
    case Field::void_ratio:
      return "void ratio e";
    case Field::coordination:
      return "contacts";
  }
  return "";
}

std::string defaultTitle(const SnapshotFiles& f, const Scene& s, Field field) {
  std::string t = f.run_id.empty()
                      ? fs::path(f.particles.empty() ? f.maps : f.particles).stem().string()
                      : "run " + f.run_id;
  if (!f.gravity.empty()) t += fmt::format(", g = {} x 9.8 m/s^2", f.gravity);
  if (!f.environment.empty()) t += ", " + f.environment;
  if (std::isfinite(s.blade_displacement))
    t += fmt::format(", blade displacement {:.1f} mm", 1e3 * s.blade_displacement);
  static const char* names[] = {"displacement since the cut began", "velocity / blade speed",
                                "void ratio", "coordination number"};
  return t + "\n" + names[static_cast<int>(field)];
}

std::string withContourNote(std::string title, const RenderOptions& o) {
  if (o.field == Field::void_ratio && o.contour)
    title += fmt::format(" (red line: e = {:g})", o.contour_value);
  return title;
}

}  // namespace

void fieldDataRange(const SnapshotFiles& files, Field field, double& lo, double& hi) {
  const Scene s = loadScene(files, field);
  valueRange(s, field, lo, hi);
  // A few disks far beyond the rest (e.g. flung out of the bin) would flatten the scale.
  const double q = valueQuantile(s, field, 0.995);
  if (q > 0 && hi > 3 * q) {
    spdlog::warn(
        "{}: {} up to {:.4g}, but 99.5 % of the disks below {:.4g}; scale set by the latter",
        files.particles.empty() ? files.maps : files.particles, fieldName(field), hi, q);
    hi = q;
  }
}

RgbImage renderSnapshot(const SnapshotFiles& files, const RenderOptions& o) {
  ensureDisplay();
  Scene s = loadScene(files, o.field);
  double lo = o.lo, hi = o.hi;
  if (!o.has_range) defaultRange(s, o.field, lo, hi);
  const int bands = o.bands >= 0 ? o.bands : (o.field == Field::velocity ? 5 : 0);
  vtkSmartPointer<vtkLookupTable> lut;
  lut.TakeReference(newViridisTable(lo, hi, bands));

  // Layout: the data left (equal axes), the colour bar right, the title on top.
  const double split_x = 0.86, split_y = o.height >= 300 ? 0.86 : 0.8;
  vtkNew<vtkRenderer> data;
  data->SetViewport(0, 0, split_x, split_y);
  data->SetBackground(1, 1, 1);
  vtkNew<vtkRenderer> bar;
  bar->SetViewport(split_x, 0, 1, split_y);
  bar->SetBackground(1, 1, 1);
  vtkNew<vtkRenderer> head;
  head->SetViewport(0, split_y, 1, 1);
  head->SetBackground(1, 1, 1);

  if (o.field == Field::void_ratio) {
    vtkNew<vtkDataSetMapper> m;
    m->SetInputData(s.maps);
    m->SetScalarModeToUseCellData();
    m->SetLookupTable(lut);
    m->UseLookupTableScalarRangeOn();
    m->ScalarVisibilityOn();
    vtkNew<vtkActor> a;
    a->SetMapper(m);
    a->GetProperty()->LightingOff();
    data->AddActor(a);
    if (o.contour) {
      // Above the ground (NaN) counts as loose, so the line also follows the surface.
      auto e = vtkSmartPointer<vtkImageData>::New();
      e->DeepCopy(s.maps);
      auto* v = vtkDoubleArray::SafeDownCast(e->GetCellData()->GetArray("value"));
      for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
        if (!std::isfinite(v->GetValue(i))) v->SetValue(i, 10.0);
      vtkNew<vtkCellDataToPointData> c2p;
      c2p->SetInputData(e);
      vtkNew<vtkContourFilter> contour;
      contour->SetInputConnection(c2p->GetOutputPort());
      contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "value");
      contour->SetValue(0, o.contour_value);
      vtkNew<vtkPolyDataMapper> cm;
      cm->SetInputConnection(contour->GetOutputPort());
      cm->ScalarVisibilityOff();
      vtkNew<vtkActor> ca;
      ca->SetMapper(cm);
      ca->SetPosition(0, 0, 1e-3);
      ca->GetProperty()->SetColor(0.85, 0.1, 0.1);
      ca->GetProperty()->SetLineWidth(3);
      ca->GetProperty()->LightingOff();
      data->AddActor(ca);
    }
  } else {
    vtkNew<vtkRegularPolygonSource> disk;
    disk->SetNumberOfSides(20);
    disk->SetRadius(1.0);
    disk->GeneratePolygonOn();
    disk->GeneratePolylineOff();
    vtkNew<vtkGlyph3DMapper> m;
    m->SetInputData(s.particles);
    m->SetSourceConnection(disk->GetOutputPort());
    m->SetScaleArray("radius");
    m->SetScaleModeToScaleByMagnitude();
    m->SetScaleFactor(1.0);
    m->ScalingOn();
    m->OrientOff();
    m->SetLookupTable(lut);
    m->UseLookupTableScalarRangeOn();
    m->ScalarVisibilityOn();
    m->SetScalarModeToUsePointData();
    vtkNew<vtkActor> a;
    a->SetMapper(m);
    a->GetProperty()->LightingOff();
    data->AddActor(a);
  }

  // The bin (floor and side walls) and the blade.
  const double top = s.y1;
  // A scale bar under the floor's right end: the axes are equal, so one length says it all.
  const double bar_len = scaleBarLength(s.length);
  const double bar_y = 0.45 * s.y0, bar_x1 = s.length, bar_x0 = bar_x1 - bar_len;
  data->AddActor(polyline({{bar_x0, bar_y}, {bar_x1, bar_y}}, 2e-3, {0, 0, 0}, 4));
  vtkNew<vtkTextActor> bar_text;
  bar_text->SetInput(fmt::format("{:g} mm", 1e3 * bar_len).c_str());
  bar_text->GetTextProperty()->SetColor(0, 0, 0);
  bar_text->GetTextProperty()->SetFontSize(std::max(10, std::min(o.width, 2 * o.height) / 75));
  bar_text->GetTextProperty()->SetJustificationToRight();
  bar_text->GetTextProperty()->SetVerticalJustificationToCentered();
  bar_text->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  bar_text->GetPositionCoordinate()->SetValue(bar_x0 - 0.01 * s.length, bar_y, 0);
  data->AddActor2D(bar_text);
  data->AddActor(
      polyline({{0, top}, {0, 0}, {s.length, 0}, {s.length, top}}, 2e-3, {0.3, 0.3, 0.3}, 2));
  if (s.has_blade)
    data->AddActor(
        polyline({{s.blade[0], s.blade[1]}, {s.blade[2], s.blade[3]}}, 2e-3, {0, 0, 0}, 5));

  // Equal axes: a parallel camera framing [x0, x1] x [y0, y1] in the data viewport.
  const double vw = split_x * o.width, vh = split_y * o.height;
  const double w = s.x1 - s.x0, h = s.y1 - s.y0;
  const double cx = 0.5 * (s.x0 + s.x1), cy = 0.5 * (s.y0 + s.y1);
  vtkCamera* cam = data->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(cx, cy, 0);
  cam->SetPosition(cx, cy, 1.0);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(1.03 * std::max(0.5 * h, 0.5 * w * vh / vw));
  cam->SetClippingRange(0.5, 1.5);

  vtkNew<vtkScalarBarActor> sb;
  sb->SetLookupTable(lut);
  sb->SetTitle(barTitle(o.field).c_str());
  sb->SetNumberOfLabels(bands > 0 ? bands + 1 : 6);
  sb->SetMaximumNumberOfColors(bands > 0 ? bands : 256);
  sb->SetLabelFormat(hi - lo >= 10 ? "%.0f" : (hi - lo >= 1 ? "%.1f" : "%.2f"));
  sb->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  sb->GetPositionCoordinate()->SetValue(0.08, 0.04);
  sb->SetWidth(0.84);
  sb->SetHeight(0.9);
  sb->SetBarRatio(0.3);
  sb->SetVerticalTitleSeparation(std::max(4, o.height / 60));
  sb->UnconstrainedFontSizeOn();
  const int font = std::max(10, std::min(o.width, 2 * o.height) / 60);
  for (vtkTextProperty* tp : {sb->GetTitleTextProperty(), sb->GetLabelTextProperty()}) {
    tp->SetColor(0, 0, 0);
    tp->SetFontSize(font);
    tp->BoldOff();
    tp->ItalicOff();
    tp->ShadowOff();
  }
  bar->AddActor2D(sb);

  vtkNew<vtkTextActor> title;
  title->SetInput(
      (o.title.empty() ? withContourNote(defaultTitle(files, s, o.field), o) : o.title).c_str());
  title->GetTextProperty()->SetColor(0, 0, 0);
  title->GetTextProperty()->SetFontSize(font + 2);
  title->GetTextProperty()->SetJustificationToCentered();
  title->GetTextProperty()->SetVerticalJustificationToCentered();
  title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  title->GetPositionCoordinate()->SetValue(0.5, 0.5);
  head->AddActor2D(title);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(o.width, o.height);
  window->AddRenderer(data);
  window->AddRenderer(bar);
  window->AddRenderer(head);
  RgbImage im = captureWindow(window);
  window->Finalize();
  return im;
}

int runRender(const std::string& snapshot, const std::string& out, const RenderOptions& options) {
  const SnapshotFiles files = locateSnapshot(snapshot);
  const RgbImage im = renderSnapshot(files, options);
  writePng(out, im);
  spdlog::info("wrote {} ({}x{})", out, im.width, im.height);
  return 0;
}

}  // namespace regolith::analysis
