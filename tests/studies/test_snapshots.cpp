#include "studies/snapshots.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkType.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

namespace regolith::studies {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// Area of the cap of height h cut from a disk of radius r. Long double: acos near 1 loses
// digits that a thin cap needs.
double capArea(double r, double h) {
  const long double R = r, d = R - h;
  return static_cast<double>(R * R * std::acos(d / R) - d * std::sqrt(R * R - d * d));
}

// Midpoint rule over x of the chord length inside [y0, y1]: independent of the closed form.
double midpointArea(double xc, double yc, double r, double x0, double x1, double y0, double y1,
                    int n) {
  const double h = (x1 - x0) / n;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double u = x0 + (k + 0.5) * h - xc;
    if (std::abs(u) >= r) continue;
    const double s = std::sqrt(r * r - u * u);
    sum += std::max(0.0, std::min(y1, yc + s) - std::max(y0, yc - s));
  }
  return sum * h;
}

// ---- diskAreaInRectangle --------------------------------------------------------------------

TEST(DiskArea, WholeDiskInside) {
  const double r = 0.7;
  EXPECT_NEAR(diskAreaInRectangle(1.0, 2.0, r, -5, 5, -5, 5), kPi * r * r, 1e-14);
  // Rectangle exactly the bounding box.
  EXPECT_NEAR(diskAreaInRectangle(1.0, 2.0, r, 0.3, 1.7, 1.3, 2.7), kPi * r * r, 1e-14);
}

TEST(DiskArea, HalfThroughCentre) {
  const double r = 0.3, xc = -1.2, yc = 0.4, half = 0.5 * kPi * r * r;
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, xc, 10, -10, 10), half, 1e-15);
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -10, xc, -10, 10), half, 1e-15);
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -10, 10, yc, 10), half, 1e-15);
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -10, 10, -10, yc), half, 1e-15);
}

TEST(DiskArea, Quadrant) {
  const double r = 2.0, xc = 3.0, yc = -1.0, quarter = 0.25 * kPi * r * r;
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, xc, 9, yc, 9), quarter, 1e-13);
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -9, xc, yc, 9), quarter, 1e-13);
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -9, xc, -9, yc), quarter, 1e-13);
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, xc, 9, -9, yc), quarter, 1e-13);
}

TEST(DiskArea, ThinStripIsCircularSegment) {
  const double r = 1.5, xc = 0.2, yc = 0.1;
  for (double h : {1e-3, 0.05, 0.4}) {
    const double cap = capArea(r, h);
    // Caps on each of the four sides.
    EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -9, 9, yc + r - h, 9), cap, 1e-12 * cap) << h;
    EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -9, 9, -9, yc - r + h), cap, 1e-12 * cap) << h;
    EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, xc + r - h, 9, -9, 9), cap, 1e-12 * cap) << h;
    EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -9, xc - r + h, -9, 9), cap, 1e-12 * cap) << h;
  }
  // A thin band off the centre line: the difference of two caps.
  const double d = 0.6, t = 0.01;
  const double band = capArea(r, r - d) - capArea(r, r - d - t);
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, -9, 9, yc + d, yc + d + t), band, 1e-12 * band);
  EXPECT_NEAR(diskAreaInRectangle(xc, yc, r, xc - d - t, xc - d, -9, 9), band, 1e-12 * band);
}

TEST(DiskArea, OutsideIsZero) {
  const double r = 1.0;
  EXPECT_EQ(diskAreaInRectangle(0, 0, r, 2, 3, -1, 1), 0.0);
  EXPECT_EQ(diskAreaInRectangle(0, 0, r, -1, 1, -3, -1), 0.0);  // touching the bottom
  // Inside the bounding box's corner but outside the circle.
  EXPECT_EQ(diskAreaInRectangle(0, 0, r, 0.75, 1.0, 0.75, 1.0), 0.0);
  EXPECT_EQ(diskAreaInRectangle(0, 0, r, -1.0, -0.75, -1.0, -0.75), 0.0);
  // Empty rectangle and zero radius.
  EXPECT_EQ(diskAreaInRectangle(0, 0, r, 0.5, 0.5, -1, 1), 0.0);
  EXPECT_EQ(diskAreaInRectangle(0, 0, 0.0, -1, 1, -1, 1), 0.0);
}

TEST(DiskArea, RectangleInsideDiskIsItsOwnArea) {
  EXPECT_DOUBLE_EQ(diskAreaInRectangle(0, 0, 1.0, -0.5, 0.2, 0.1, 0.6), 0.7 * 0.5);
  // Corner region partly outside: strictly less than the rectangle.
  EXPECT_LT(diskAreaInRectangle(0, 0, 1.0, 0.5, 0.9, 0.5, 0.9), 0.4 * 0.4);
}

TEST(DiskArea, ThreeByThreeTilingSumsToDisk) {
  const double xc = 0.37, yc = -0.21, r = 0.9;
  // Uneven cuts through the disk; the outer lines lie beyond it.
  const double xs[4] = {-1.0, 0.1, 0.55, 1.5}, ys[4] = {-1.3, -0.5, 0.3, 0.8};
  double sum = 0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      sum += diskAreaInRectangle(xc, yc, r, xs[i], xs[i + 1], ys[j], ys[j + 1]);
  EXPECT_NEAR(sum, kPi * r * r, 1e-12 * kPi * r * r);
}

TEST(DiskArea, MatchesMidpointRule) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), size(0.05, 1.5);
  for (int trial = 0; trial < 40; ++trial) {
    const double r = size(rng);
    const double x0 = pos(rng), y0 = pos(rng), x1 = x0 + size(rng), y1 = y0 + size(rng);
    const double xc = pos(rng), yc = pos(rng);
    const double exact = diskAreaInRectangle(xc, yc, r, x0, x1, y0, y1);
    const double approx = midpointArea(xc, yc, r, x0, x1, y0, y1, 200000);
    EXPECT_NEAR(exact, approx, 1e-7 * kPi * r * r)
        << "disk (" << xc << ", " << yc << ", " << r << ") rect [" << x0 << ", " << x1 << "] x ["
        << y0 << ", " << y1 << "]";
  }
}

// ---- gridMaps -------------------------------------------------------------------------------

// n x n touching disks of radius r, centres at ((2i+1) r, (2j+1) r), all moving at (vx, vy).
core::Particles squareLattice(int n, double r, double vx, double vy) {
  core::Particles p;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k =
          p.add(static_cast<std::uint32_t>(j * n + i), (2 * i + 1) * r, (2 * j + 1) * r, r, 2650.0);
      p.vx[k] = vx;
      p.vy[k] = vy;
    }
  return p;
}

TEST(GridMaps, SquareLatticeWholeDisksPerCell) {
  const double r = 0.005;
  const core::Particles p = squareLattice(8, r, 0.3, 0.4);
  // Cells of 2 x 2 disks, edges on the tangent lines; two empty columns on the right.
  const GridMap g = gridMaps(p, 0.0, 0.0, 24 * r, 16 * r, 4 * r);
  ASSERT_EQ(g.nx, 6);
  ASSERT_EQ(g.ny, 4);
  ASSERT_EQ(g.solid_fraction.size(), 24u);
  const double e = 4.0 / kPi - 1.0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = j * g.nx + i;
      if (i < 4) {
        EXPECT_NEAR(g.solid_fraction[c], kPi / 4, 1e-12) << i << "," << j;
        EXPECT_NEAR(g.void_ratio[c], e, 1e-12 * e) << i << "," << j;
        EXPECT_NEAR(g.speed[c], 0.5, 1e-14) << i << "," << j;
      } else {
        EXPECT_EQ(g.solid_fraction[c], 0.0) << i << "," << j;
        EXPECT_TRUE(std::isnan(g.void_ratio[c])) << i << "," << j;
        EXPECT_TRUE(std::isnan(g.speed[c])) << i << "," << j;
      }
    }
}

TEST(GridMaps, SquareLatticeCellsThroughCentres) {
  const double r = 0.005;
  const core::Particles p = squareLattice(8, r, -0.6, 0.8);
  // Edges through the disks' centres: every cell holds four quarter disks.
  const GridMap g = gridMaps(p, r, r, 15 * r, 15 * r, 2 * r);
  ASSERT_EQ(g.nx, 7);
  ASSERT_EQ(g.ny, 7);
  const double e = 4.0 / kPi - 1.0;
  for (std::size_t c = 0; c < g.void_ratio.size(); ++c) {
    EXPECT_NEAR(g.void_ratio[c], e, 1e-12 * e) << c;
    EXPECT_NEAR(g.speed[c], 1.0, 1e-14) << c;
  }
}

TEST(GridMaps, CellCountRoundsUpAndTotalAreaIsKept) {
  core::Particles p;
  p.add(0, 0.031, 0.027, 0.012, 1000.0);
  p.add(1, 0.005, 0.052, 0.008, 1000.0);  // partly left of the grid
  const GridMap g = gridMaps(p, 0.0, 0.0, 0.045, 0.07, 0.01);
  EXPECT_EQ(g.nx, 5);  // ceil(4.5)
  EXPECT_EQ(g.ny, 7);  // 0.07 / 0.01 is 7.000000000000001: no sliver row from rounding
  double area = 0;
  for (double s : g.solid_fraction) area += s * 0.01 * 0.01;
  const double inside =
      kPi * 0.012 * 0.012 + diskAreaInRectangle(0.005, 0.052, 0.008, 0, 0.05, 0, 0.07);
  EXPECT_NEAR(area, inside, 1e-16);
}

TEST(GridMaps, SpeedIsAreaWeighted) {
  core::Particles p;
  p.add(0, 2.0, 2.0, 1.0, 1000.0);
  p.add(1, 6.0, 5.0, 2.0, 1000.0);
  p.vx[0] = 1.0;
  p.vy[1] = -4.0;
  const GridMap g = gridMaps(p, 0.0, 0.0, 10.0, 10.0, 10.0);
  ASSERT_EQ(g.speed.size(), 1u);
  EXPECT_NEAR(g.speed[0], (1.0 * 1.0 + 4.0 * 4.0) / 5.0, 1e-14);
  EXPECT_NEAR(g.solid_fraction[0], 5.0 * kPi / 100.0, 1e-15);
}

TEST(GridMaps, SparseCellHasSpeedButNoVoidRatio) {
  core::Particles p;
  p.add(0, 0.5, 0.5, 0.1, 1000.0);  // solid fraction pi/100 < 0.05
  p.vy[0] = 2.0;
  const GridMap g = gridMaps(p, 0.0, 0.0, 1.0, 1.0, 1.0);
  EXPECT_NEAR(g.solid_fraction[0], kPi / 100, 1e-15);
  EXPECT_TRUE(std::isnan(g.void_ratio[0]));
  EXPECT_DOUBLE_EQ(g.speed[0], 2.0);
}

TEST(GridMaps, RejectsBadGrid) {
  core::Particles p;
  EXPECT_THROW(gridMaps(p, 0, 0, 1, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(gridMaps(p, 0, 0, -1, 1, 0.1), std::invalid_argument);
}

// ---- files ----------------------------------------------------------------------------------

class SnapshotFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "regolith_snapshots_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // No temporary names left behind.
  void expectNoTmpFiles() const {
    for (const auto& f : fs::recursive_directory_iterator(dir_))
      EXPECT_EQ(f.path().filename().string().find(".tmp"), std::string::npos) << f.path();
  }

  fs::path dir_;
};

ParticleSnapshot sampleSnapshot(double blade_displacement) {
  ParticleSnapshot s;
  s.time = 1.25;
  s.blade_displacement = blade_displacement;
  s.blade_speed = 0.02;
  s.blade[0] = 0.1;
  s.blade[1] = 0.05;
  s.blade[2] = 0.12;
  s.blade[3] = 0.3;
  s.bin[0] = 0.8;
  s.bin[1] = 0.2;
  s.id = {7, 3, 4000000000u};
  s.x = {0.01, 0.02, 0.035};
  s.y = {0.005, 0.012, 0.02};
  s.radius = {0.001, 0.0015, 0.002};
  s.vx = {0.01, -0.03, 0.0};
  s.vy = {0.0, 0.04, -0.005};
  s.ux = {1e-4, -2e-4, 0.0};
  s.uy = {3e-4, 0.0, -5e-5};
  s.rotation = {0.5, -1.0, 3.0};
  s.coordination = {3, 0, 5};
  return s;
}

vtkDataArray* requireArray(vtkFieldData* fd, const char* name, int components, vtkIdType tuples) {
  vtkDataArray* a = fd->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  if (!a) return nullptr;
  EXPECT_EQ(a->GetNumberOfComponents(), components) << name;
  EXPECT_EQ(a->GetNumberOfTuples(), tuples) << name;
  return a;
}

// Tuple k of array `name` has exactly the components v.
void expectTuple(vtkFieldData* fd, const char* name, vtkIdType k, std::initializer_list<double> v) {
  vtkDataArray* a = fd->GetArray(name);
  ASSERT_NE(a, nullptr) << name;
  ASSERT_EQ(a->GetNumberOfComponents(), static_cast<int>(v.size())) << name;
  ASSERT_LT(k, a->GetNumberOfTuples()) << name;
  int c = 0;
  for (double x : v) {
    EXPECT_DOUBLE_EQ(a->GetComponent(k, c), x) << name << "[" << k << "][" << c << "]";
    ++c;
  }
}

void expectParticleFile(const std::string& file, const ParticleSnapshot& s) {
  vtkNew<vtkXMLPolyDataReader> reader;
  ASSERT_TRUE(reader->CanReadFile(file.c_str())) << file;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  const auto n = static_cast<vtkIdType>(s.id.size());
  ASSERT_EQ(poly->GetNumberOfPoints(), n);
  EXPECT_EQ(poly->GetNumberOfVerts(), n);
  EXPECT_EQ(poly->GetNumberOfCells(), n);
  vtkPointData* pd = poly->GetPointData();
  EXPECT_EQ(pd->GetNumberOfArrays(), 9);
  for (const char* name :
       {"id", "radius", "speed_ratio", "displacement_magnitude", "rotation", "coordination"})
    requireArray(pd, name, 1, n);
  for (const char* name : {"velocity", "velocity_ratio", "displacement"})
    requireArray(pd, name, 3, n);
  ASSERT_NE(pd->GetArray("id"), nullptr);
  EXPECT_EQ(pd->GetArray("id")->GetDataType(), VTK_UNSIGNED_INT);
  ASSERT_NE(pd->GetArray("coordination"), nullptr);
  EXPECT_EQ(pd->GetArray("coordination")->GetDataType(), VTK_INT);

  const double v = s.blade_speed;
  for (vtkIdType k = 0; k < n; ++k) {
    double xyz[3];
    poly->GetPoint(k, xyz);
    EXPECT_DOUBLE_EQ(xyz[0], s.x[k]);
    EXPECT_DOUBLE_EQ(xyz[1], s.y[k]);
    EXPECT_EQ(xyz[2], 0.0);
    expectTuple(pd, "id", k, {static_cast<double>(s.id[k])});
    expectTuple(pd, "radius", k, {s.radius[k]});
    expectTuple(pd, "velocity", k, {s.vx[k], s.vy[k], 0.0});
    expectTuple(pd, "speed_ratio", k, {std::hypot(s.vx[k], s.vy[k]) / v});
    expectTuple(pd, "velocity_ratio", k, {s.vx[k] / v, s.vy[k] / v, 0.0});
    expectTuple(pd, "displacement", k, {s.ux[k], s.uy[k], 0.0});
    expectTuple(pd, "displacement_magnitude", k, {std::hypot(s.ux[k], s.uy[k])});
    expectTuple(pd, "rotation", k, {s.rotation[k]});
    expectTuple(pd, "coordination", k, {static_cast<double>(s.coordination[k])});
  }
  vtkFieldData* fd = poly->GetFieldData();
  EXPECT_EQ(fd->GetNumberOfArrays(), 5);
  for (const char* name : {"time", "blade_displacement", "blade_speed"})
    requireArray(fd, name, 1, 1);
  requireArray(fd, "blade", 4, 1);
  requireArray(fd, "bin", 2, 1);
  expectTuple(fd, "time", 0, {s.time});
  expectTuple(fd, "blade_displacement", 0, {s.blade_displacement});
  expectTuple(fd, "blade_speed", 0, {s.blade_speed});
  expectTuple(fd, "blade", 0, {s.blade[0], s.blade[1], s.blade[2], s.blade[3]});
  expectTuple(fd, "bin", 0, {s.bin[0], s.bin[1]});
}

std::string readText(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST_F(SnapshotFiles, ParticleSnapshotRoundTrip) {
  const ParticleSnapshot s = sampleSnapshot(0.004);
  writeParticleSnapshot(path("p.vtp"), s);
  expectParticleFile(path("p.vtp"), s);
  // Binary appended, compressed: the header says so.
  const std::string text = readText(path("p.vtp"));
  EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  expectNoTmpFiles();
}

TEST_F(SnapshotFiles, EmptyParticleSnapshot) {
  ParticleSnapshot s;
  s.blade_speed = 0.02;
  writeParticleSnapshot(path("empty.vtp"), s);
  expectParticleFile(path("empty.vtp"), s);
  expectNoTmpFiles();
}

TEST_F(SnapshotFiles, GridMapRoundTrip) {
  core::Particles p;
  p.add(0, 0.015, 0.012, 0.008, 1000.0);
  p.add(1, 0.03, 0.01, 0.006, 1000.0);
  p.vx[0] = 0.02;
  p.vy[1] = -0.01;
  GridMap g = gridMaps(p, 0.0, 0.0, 0.05, 0.03, 0.01);
  g.time = 2.5;
  g.blade_displacement = 0.01;
  ASSERT_EQ(g.nx, 5);
  ASSERT_EQ(g.ny, 3);
  ASSERT_TRUE(std::isnan(g.speed[4]));  // the right-hand column is empty
  writeGridMap(path("g.vti"), g);

  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path("g.vti").c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 6);
  EXPECT_EQ(dims[1], 4);
  EXPECT_EQ(dims[2], 1);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  EXPECT_EQ(origin[0], 0.0);
  EXPECT_EQ(origin[1], 0.0);
  EXPECT_DOUBLE_EQ(spacing[0], 0.01);
  EXPECT_DOUBLE_EQ(spacing[1], 0.01);
  ASSERT_EQ(image->GetNumberOfCells(), 15);
  vtkCellData* cd = image->GetCellData();
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"solid_fraction", &g.solid_fraction}, {"void_ratio", &g.void_ratio}, {"speed", &g.speed}};
  for (const auto& [name, values] : arrays) {
    vtkDataArray* a = requireArray(cd, name, 1, 15);
    if (!a) continue;
    for (vtkIdType c = 0; c < 15; ++c) {
      const double want = (*values)[c], got = a->GetComponent(c, 0);
      if (std::isnan(want))
        EXPECT_TRUE(std::isnan(got)) << name << "[" << c << "]";
      else
        EXPECT_EQ(got, want) << name << "[" << c << "]";  // binary: bit exact
    }
  }
  EXPECT_EQ(image->GetFieldData()->GetNumberOfArrays(), 2);
  expectTuple(image->GetFieldData(), "time", 0, {2.5});
  expectTuple(image->GetFieldData(), "blade_displacement", 0, {0.01});
  expectNoTmpFiles();
}

TEST_F(SnapshotFiles, CollectionIndexesTwoSnapshots) {
  // Keys whose shortest round-trip text is long.
  const double keys[2] = {0.1, 1.0 / 3.0};
  std::vector<CollectionEntry> entries;
  std::vector<ParticleSnapshot> snaps;
  for (int k = 0; k < 2; ++k) {
    snaps.push_back(sampleSnapshot(keys[k]));
    const std::string name = "particles_" + std::to_string(k) + ".vtp";
    writeParticleSnapshot(path(name), snaps.back());
    entries.push_back({keys[k], name});
  }
  writeCollection(path("particles.pvd"), entries);
  EXPECT_NE(readText(path("particles.pvd")).find("timestep=\"0.3333333333333333\""),
            std::string::npos);

  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path("particles.pvd").c_str());
  ASSERT_EQ(parser->Parse(), 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  ASSERT_EQ(collection->GetNumberOfNestedElements(), 2);
  for (int k = 0; k < 2; ++k) {
    vtkXMLDataElement* ds = collection->GetNestedElement(k);
    EXPECT_STREQ(ds->GetName(), "DataSet");
    EXPECT_STREQ(ds->GetAttribute("part"), "0");
    ASSERT_NE(ds->GetAttribute("timestep"), nullptr);
    EXPECT_EQ(std::strtod(ds->GetAttribute("timestep"), nullptr), keys[k]);  // round trip
    ASSERT_NE(ds->GetAttribute("file"), nullptr);
    expectParticleFile(path(ds->GetAttribute("file")), snaps[k]);
  }
  expectNoTmpFiles();
}

TEST_F(SnapshotFiles, FailuresNameThePathAndLeaveNothing) {
  const std::string missing = path("no_such_dir/x");
  const auto expectFailure = [&](const auto& write, const std::string& file) {
    try {
      write(file);
      ADD_FAILURE() << "no exception for " << file;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  };
  expectFailure([](const std::string& f) { writeParticleSnapshot(f, sampleSnapshot(0)); },
                missing + ".vtp");
  core::Particles p;
  const GridMap g = gridMaps(p, 0, 0, 1, 1, 0.5);
  expectFailure([&](const std::string& f) { writeGridMap(f, g); }, missing + ".vti");
  expectFailure(
      [](const std::string& f) {
        writeCollection(f, {{0.0, "a.vtp"}});
      },
      missing + ".pvd");
  expectNoTmpFiles();

  ParticleSnapshot bad = sampleSnapshot(0);
  bad.rotation.pop_back();
  EXPECT_THROW(writeParticleSnapshot(path("bad.vtp"), bad), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path("bad.vtp")));
}

}  // namespace
}  // namespace regolith::studies
