#include "studies/snapshots.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeUInt32Array.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include "tables/results.hpp"

namespace regolith::studies {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinSolidForVoidRatio = 0.05;  // below it (1 - s) / s is noise, not a state
// A cell count a rounding error above an integer is that integer, not one more sliver cell.
constexpr double kCellCountTolerance = 1e-9;

// ---- geometry -------------------------------------------------------------------------------

// Half chord sqrt(r^2 - c^2) where the line at c cuts the circle (0 outside it); the factored
// form keeps its digits near the rim, where thin caps need them.
double halfChord(double c, double r) {
  return std::sqrt(std::max(0.0, (r - c) * (r + c)));
}

// Integral of sqrt(r^2 - u^2) over [p, q], -r <= p <= q <= r: (u s(u) + r^2 asin(u/r)) / 2
// between the ends, with the asin difference taken as the angle between the rim points
// (p, s(p)) and (q, s(q)) so that a sliver near the rim does not cancel two values near pi/2.
double chordIntegral(double p, double q, double r) {
  const double sp = halfChord(p, r), sq = halfChord(q, r);
  const double angle = std::atan2(std::abs(q * sp - p * sq), p * q + sp * sq);
  return 0.5 * (q * sq - p * sp + r * r * angle);
}

// ---- validation -----------------------------------------------------------------------------

void checkLength(const std::string& path, const char* name, std::size_t got, std::size_t want) {
  if (got != want)
    throw std::invalid_argument(
        fmt::format("{}: snapshot array '{}' has {} values, expected {}", path, name, got, want));
}

void checkSnapshot(const std::string& path, const ParticleSnapshot& s) {
  const std::size_t n = s.id.size();
  checkLength(path, "x", s.x.size(), n);
  checkLength(path, "y", s.y.size(), n);
  checkLength(path, "radius", s.radius.size(), n);
  checkLength(path, "vx", s.vx.size(), n);
  checkLength(path, "vy", s.vy.size(), n);
  checkLength(path, "ux", s.ux.size(), n);
  checkLength(path, "uy", s.uy.size(), n);
  checkLength(path, "rotation", s.rotation.size(), n);
  checkLength(path, "coordination", s.coordination.size(), n);
}

// ---- VTK helpers ----------------------------------------------------------------------------

// Collects a writer's error messages so they go into the exception, not onto stderr.
struct ErrorCapture {
  std::string message;
  void onError(vtkObject*, unsigned long, void* data) {
    // VTK's text is "ERROR: In file, line N\nClass (address): what\n\n"; keep the "what" lines.
    std::istringstream lines(data ? static_cast<const char*>(data) : "unknown VTK error");
    for (std::string line; std::getline(lines, line);) {
      if (line.empty() || line.starts_with("ERROR: In ")) continue;
      if (!message.empty()) message += "; ";
      message += line;
    }
  }
};

vtkNew<vtkDoubleArray> doubleArray(const char* name, int components, vtkIdType tuples) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

void addFieldScalar(vtkFieldData* fd, const char* name, double v) {
  auto a = doubleArray(name, 1, 1);
  a->SetValue(0, v);
  fd->AddArray(a);
}

void addFieldTuple(vtkFieldData* fd, const char* name, const double* v, int n) {
  auto a = doubleArray(name, n, 1);
  for (int k = 0; k < n; ++k) a->SetValue(k, v[k]);
  fd->AddArray(a);
}

void removeQuietly(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

// Writes with a `Writer` to path + ".tmp" (the XML writers do not look at the extension) and
// renames it into place, so a file under its final name is always whole.
template <class Writer>
void writeAtomically(vtkDataObject* data, const std::string& path) {
  const std::string tmp = path + ".tmp";
  ErrorCapture errors, pipeline;  // the pipeline only repeats that the writer failed
  vtkNew<Writer> writer;          // declared after its observers, so it goes first
  writer->AddObserver(vtkCommand::ErrorEvent, &errors, &ErrorCapture::onError);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, &pipeline, &ErrorCapture::onError);
  writer->SetInputData(data);
  writer->SetFileName(tmp.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  if (writer->Write() != 1 || !errors.message.empty()) {
    removeQuietly(tmp);
    throw std::runtime_error(
        fmt::format("{}: cannot write VTK file: {}", path,
                    errors.message.empty() ? "writer failed" : errors.message));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    removeQuietly(tmp);
    throw std::runtime_error(
        fmt::format("{}: cannot rename {} into place: {}", path, tmp, ec.message()));
  }
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

double diskAreaInRectangle(double xc, double yc, double r, double x0, double x1, double y0,
                           double y1) {
  if (!(r > 0)) return 0.0;
  // Disk-centred coordinates, clipped to the disk's bounding box.
  const double a = std::max(x0 - xc, -r), b = std::min(x1 - xc, r);
  const double lo = std::max(y0 - yc, -r), hi = std::min(y1 - yc, r);
  if (!(a < b) || !(lo < hi)) return 0.0;
  // Rectangle inside the disk: the common cell deep in a packing, exact without cancellation.
  const double r2 = r * r;
  const double far_x = std::max(-a, b), far_y = std::max(-lo, hi);
  if (far_x * far_x + far_y * far_y <= r2) return (b - a) * (hi - lo);

  // Integrate the chord length inside [lo, hi] over u in [a, b]. Between the points where the
  // circle crosses y = lo or y = hi, the chord's top is either hi or the circle and its bottom
  // lo or the circle, so each piece has a closed form.
  const double wl = halfChord(lo, r), wh = halfChord(hi, r);
  std::array<double, 6> cuts = {a, b, -wl, wl, -wh, wh};
  std::sort(cuts.begin(), cuts.end());
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double p = std::max(cuts[k], a), q = std::min(cuts[k + 1], b);
    if (!(p < q)) continue;
    const double m = 0.5 * (p + q), s = halfChord(m, r);
    const double top = std::min(hi, s), bottom = std::max(lo, -s);
    if (top <= bottom) continue;  // the strip misses the disk on this piece
    const double arc = chordIntegral(p, q, r);
    area += (hi < s ? hi * (q - p) : arc) - (lo > -s ? lo * (q - p) : -arc);
  }
  return std::clamp(area, 0.0, std::numbers::pi * r2);
}

GridMap gridMaps(const core::Particles& p, double x0, double y0, double x1, double y1, double cell) {
  if (!(cell > 0) || !std::isfinite(cell) || !std::isfinite(x0) || !std::isfinite(y0) ||
      !(x1 > x0) || !(y1 > y0) || !std::isfinite(x1) || !std::isfinite(y1))
    throw std::invalid_argument(
        fmt::format("gridMaps: bad grid [{}, {}] x [{}, {}], cell {}", x0, x1, y0, y1, cell));
  const auto cells = [cell](double length) {
    const double n = std::ceil(length / cell - kCellCountTolerance);
    if (n > 1e8) throw std::invalid_argument(fmt::format("gridMaps: {} cells across", n));
    return std::max(1, static_cast<int>(n));
  };
  GridMap g;
  g.x0 = x0;
  g.y0 = y0;
  g.cell = cell;
  g.nx = cells(x1 - x0);
  g.ny = cells(y1 - y0);
  const std::size_t n_cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  std::vector<double> area(n_cells, 0.0), area_speed(n_cells, 0.0);

  // First and last cell index a span [lo, hi] touches, or false if it misses the grid.
  const auto span = [cell](double lo, double hi, double origin, int n, int& first, int& last) {
    const double f = std::floor((lo - origin) / cell), l = std::floor((hi - origin) / cell);
    if (l < 0 || f > n - 1) return false;
    first = static_cast<int>(std::max(f, 0.0));
    last = static_cast<int>(std::min(l, static_cast<double>(n - 1)));
    return true;
  };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double x = p.x[k], y = p.y[k], r = p.r[k];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r))
      throw std::invalid_argument(fmt::format("gridMaps: disk {} is not finite", p.id[k]));
    if (!(r > 0)) continue;
    int i0, i1, j0, j1;
    if (!span(x - r, x + r, x0, g.nx, i0, i1) || !span(y - r, y + r, y0, g.ny, j0, j1)) continue;
    const double speed = std::hypot(p.vx[k], p.vy[k]);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        // Edges from the index, so neighbouring cells share them exactly.
        const double a = diskAreaInRectangle(x, y, r, x0 + i * cell, x0 + (i + 1) * cell,
                                             y0 + j * cell, y0 + (j + 1) * cell);
        const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
        area[c] += a;
        area_speed[c] += a * speed;
      }
    }
  }

  const double cell_area = cell * cell;
  g.solid_fraction.resize(n_cells);
  g.void_ratio.resize(n_cells);
  g.speed.resize(n_cells);
  for (std::size_t c = 0; c < n_cells; ++c) {
    const double s = area[c] / cell_area;
    g.solid_fraction[c] = s;
    g.void_ratio[c] = s < kMinSolidForVoidRatio ? kNaN : (1.0 - s) / s;
    g.speed[c] = area[c] > 0 ? area_speed[c] / area[c] : kNaN;
  }
  return g;
}

void writeParticleSnapshot(const std::string& vtp_path, const ParticleSnapshot& s) {
  checkSnapshot(vtp_path, s);
  const auto n = static_cast<vtkIdType>(s.id.size());
  // Ratios to a zero nominal speed are undefined, not infinite.
  const double inv_v = s.blade_speed != 0 ? 1.0 / s.blade_speed : kNaN;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  vtkNew<vtkTypeUInt32Array> id;
  id->SetName("id");
  id->SetNumberOfValues(n);
  vtkNew<vtkIntArray> coordination;
  coordination->SetName("coordination");
  coordination->SetNumberOfValues(n);
  auto radius = doubleArray("radius", 1, n), velocity = doubleArray("velocity", 3, n);
  auto speed_ratio = doubleArray("speed_ratio", 1, n);
  auto velocity_ratio = doubleArray("velocity_ratio", 3, n);
  auto displacement = doubleArray("displacement", 3, n);
  auto displacement_magnitude = doubleArray("displacement_magnitude", 1, n);
  auto rotation = doubleArray("rotation", 1, n);

  offsets->SetValue(0, 0);
  for (vtkIdType k = 0; k < n; ++k) {
    points->SetPoint(k, s.x[k], s.y[k], 0.0);
    offsets->SetValue(k + 1, k + 1);
    connectivity->SetValue(k, k);
    id->SetValue(k, s.id[k]);
    radius->SetValue(k, s.radius[k]);
    velocity->SetTuple3(k, s.vx[k], s.vy[k], 0.0);
    speed_ratio->SetValue(k, std::hypot(s.vx[k], s.vy[k]) * inv_v);
    velocity_ratio->SetTuple3(k, s.vx[k] * inv_v, s.vy[k] * inv_v, 0.0);
    displacement->SetTuple3(k, s.ux[k], s.uy[k], 0.0);
    displacement_magnitude->SetValue(k, std::hypot(s.ux[k], s.uy[k]));
    rotation->SetValue(k, s.rotation[k]);
    coordination->SetValue(k, s.coordination[k]);
  }
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(verts);
  vtkPointData* pd = poly->GetPointData();
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
           id, radius, velocity, speed_ratio, velocity_ratio, displacement, displacement_magnitude,
           rotation, coordination})
    pd->AddArray(a);
  vtkFieldData* fd = poly->GetFieldData();
  addFieldScalar(fd, "time", s.time);
  addFieldScalar(fd, "blade_displacement", s.blade_displacement);
  addFieldScalar(fd, "blade_speed", s.blade_speed);
  addFieldTuple(fd, "blade", s.blade, 4);
  addFieldTuple(fd, "bin", s.bin, 2);

  writeAtomically<vtkXMLPolyDataWriter>(poly, vtp_path);
}

void writeGridMap(const std::string& vti_path, const GridMap& g) {
  if (g.nx < 1 || g.ny < 1 || !(g.cell > 0))
    throw std::invalid_argument(
        fmt::format("{}: bad grid {} x {} cells of {}", vti_path, g.nx, g.ny, g.cell));
  const std::size_t n = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  checkLength(vti_path, "solid_fraction", g.solid_fraction.size(), n);
  checkLength(vti_path, "void_ratio", g.void_ratio.size(), n);
  checkLength(vti_path, "speed", g.speed.size(), n);

  vtkNew<vtkImageData> image;
  image->SetDimensions(g.nx + 1, g.ny + 1, 1);  // points at cell corners; cells x-fastest
  image->SetOrigin(g.x0, g.y0, 0.0);
  image->SetSpacing(g.cell, g.cell, g.cell);
  const auto add = [&](const char* name, const std::vector<double>& v) {
    auto a = doubleArray(name, 1, static_cast<vtkIdType>(n));
    std::copy(v.begin(), v.end(), a->GetPointer(0));
    image->GetCellData()->AddArray(a);
  };
  add("solid_fraction", g.solid_fraction);
  add("void_ratio", g.void_ratio);
  add("speed", g.speed);
  addFieldScalar(image->GetFieldData(), "time", g.time);
  addFieldScalar(image->GetFieldData(), "blade_displacement", g.blade_displacement);

  writeAtomically<vtkXMLImageDataWriter>(image, vti_path);
}

void writeCollection(const std::string& pvd_path, const std::vector<CollectionEntry>& entries) {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& e : entries) {
    // "nan"/"inf" would not parse as a ParaView timestep.
    if (!std::isfinite(e.key))
      throw std::invalid_argument(fmt::format("{}: timestep {} for '{}'", pvd_path, e.key, e.file));
    // fmt "{}" is the shortest text that reads back to the same double.
    text += fmt::format("    <DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n", e.key,
                        xmlEscape(e.file));
  }
  text += "  </Collection>\n</VTKFile>\n";
  try {
    tables::writeTextAtomically(pvd_path, text);
  } catch (const std::exception& e) {
    removeQuietly(pvd_path + ".tmp");
    throw std::runtime_error(fmt::format("{}: cannot write collection: {}", pvd_path, e.what()));
  }
}

}  // namespace regolith::studies
