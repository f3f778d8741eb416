// Off-screen rendering of snapshot field maps: the command draws with no display (its own Xvfb),
// and the PNG has the asked size, a drawn bin, a colour bar with the colour map's colours.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "analysis/colormap.hpp"
#include "analysis/headless.hpp"
#include "analysis/image.hpp"
#include "analysis/render.hpp"
#include "tests/analysis/fixture.hpp"
#include "tests/analysis/pixels.hpp"

namespace fs = std::filesystem;
using namespace regolith::tables;
using namespace regolith::analysis;
namespace fixture = regolith::fixture;
namespace pixels = regolith::pixels;

namespace {

using pixels::countNear;

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fixture::freshDir("render");
    fixture::writeSnapshotPair(dir_ + "/snapshots", 1.0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string vtp() { return dir_ + "/snapshots/particles_000.vtp"; }
  static inline std::string dir_;
};

}  // namespace

TEST(Colormap, ViridisEndsAndMonotoneLightness) {
  const Rgb a = viridis(0), b = viridis(1);
  EXPECT_NEAR(a[0], 68 / 255.0, 1e-12);
  EXPECT_NEAR(b[1], 231 / 255.0, 1e-12);
  double prev = -1;
  for (int i = 0; i <= 64; ++i) {
    const Rgb c = viridis(i / 64.0);
    const double lum = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GT(lum, prev) << i;  // perceptually ordered: lightness rises throughout
    prev = lum;
  }
}

TEST(RenderOptionsParse, SizeAndRange) {
  int w = 0, h = 0;
  parseSize("640x320", w, h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 320);
  EXPECT_THROW(parseSize("640", w, h), std::invalid_argument);
  EXPECT_THROW(parseSize("8x8", w, h), std::invalid_argument);
  double lo = 0, hi = 0;
  parseRange("0.1:0.4", lo, hi);
  EXPECT_DOUBLE_EQ(lo, 0.1);
  EXPECT_DOUBLE_EQ(hi, 0.4);
  parseRange("-2:3e-3", lo, hi);
  EXPECT_DOUBLE_EQ(lo, -2);
  EXPECT_THROW(parseRange("1:1", lo, hi), std::invalid_argument);
  EXPECT_THROW(parseRange("a:b", lo, hi), std::invalid_argument);
  EXPECT_THROW(parseField("stress"), std::invalid_argument);
}

TEST(Headless, DisplayIsUsableAfterEnsureDisplay) {
  const std::string d = ensureDisplay();
  ASSERT_FALSE(d.empty());
  ASSERT_NE(std::getenv("DISPLAY"), nullptr);
  EXPECT_EQ(d, std::getenv("DISPLAY"));
}

TEST_F(RenderTest, DisplacementMapHasSizeDisksAndSmoothColourBar) {
  RenderOptions o;
  o.field = Field::displacement;
  o.width = 600;
  o.height = 300;
  const std::string png = dir_ + "/disp.png";
  ASSERT_EQ(runRender(vtp(), png, o), 0);
  const RgbImage im = readPng(png);
  ASSERT_EQ(im.width, 600);
  ASSERT_EQ(im.height, 300);
  // The data area (left 86 %, below the title) is mostly disks in many colours.
  const auto data = regionStats(im, 0, 60, 510, 300);
  EXPECT_GT(data.non_white, 0.3);
  EXPECT_GT(data.distinct_colours, 10);
  // The colour bar (right strip) holds the map's dark and light ends and a mid colour.
  const int bx0 = 516, by0 = 40, bx1 = 600, by1 = 300;
  EXPECT_GT(regionStats(im, bx0, by0, bx1, by1).saturated, 0.05);
  for (double t : {0.0, 0.5, 1.0})
    EXPECT_GT(countNear(im, viridis(t), bx0, by0, bx1, by1, 14), 20) << t;
  // The title is drawn.
  EXPECT_GT(regionStats(im, 0, 0, 600, 40).non_white, 0.005);
  // The blade (black) is drawn where the fixture put it (x = 0.03 of a 0.12 m bin).
  EXPECT_GT(countNear(im, {0, 0, 0}, 0, 60, 510, 300, 30), 30);
}

TEST_F(RenderTest, VelocityIsBandedInFiveColours) {
  RenderOptions o;
  o.field = Field::velocity;
  o.width = 600;
  o.height = 300;
  const RgbImage im = renderSnapshot(locateSnapshot(vtp()), o);
  const int bx0 = 516, by0 = 40, bx1 = 600, by1 = 300;
  for (int i = 0; i < 5; ++i)
    EXPECT_GT(countNear(im, viridis(i / 4.0), bx0, by0, bx1, by1, 6), 30) << "band " << i;
  // Between two bands' colours there is none (banded, not smooth).
  EXPECT_LT(countNear(im, viridis(0.125), bx0, by0, bx1, by1, 4), 5);
  // Disks carry the bands too.
  EXPECT_GT(countNear(im, viridis(1.0), 0, 60, 510, 300, 6), 50);
}

TEST_F(RenderTest, VoidRatioMapWithContour) {
  RenderOptions o;
  o.field = Field::void_ratio;
  o.width = 600;
  o.height = 300;
  o.contour = true;
  o.contour_value = 0.21;
  const RgbImage with = renderSnapshot(locateSnapshot(vtp()), o);
  o.contour = false;
  const RgbImage without = renderSnapshot(locateSnapshot(vtp()), o);
  const Rgb red{0.85, 0.1, 0.1};
  EXPECT_GT(countNear(with, red, 0, 60, 510, 300, 30), 30);
  EXPECT_EQ(countNear(without, red, 0, 60, 510, 300, 30), 0);
  // The empty row above the ground is drawn in the NaN grey.
  EXPECT_GT(countNear(without, {0.85, 0.85, 0.85}, 0, 60, 510, 300, 4), 200);
  EXPECT_GT(regionStats(without, 0, 60, 510, 300).distinct_colours, 6);
}

TEST_F(RenderTest, MissingFileIsAnError) {
  RenderOptions o;
  EXPECT_THROW(runRender(dir_ + "/nope.vtp", dir_ + "/x.png", o), std::runtime_error);
}

// A real snapshot of the smoke study (lunar, 1 g, blade at 16.5 mm), kept in tests/analysis/data.
TEST(RenderSmokeSnapshot, VelocityMapWithTitleFromRunJson) {
  const std::string vtp =
      std::string(ANALYSIS_TEST_DATA) + "/smoke_run/snapshots/particles_002.vtp";
  const SnapshotFiles f = locateSnapshot(vtp);
  EXPECT_EQ(f.run_id, "8279fa934b09");
  EXPECT_EQ(f.environment, "lunar");
  EXPECT_EQ(f.gravity, "1");
  EXPECT_FALSE(f.maps.empty());  // maps_002.vti beside it
  RenderOptions o;
  o.field = Field::velocity;
  o.width = 700;
  o.height = 320;
  const RgbImage im = renderSnapshot(f, o);
  ASSERT_EQ(im.width, 700);
  ASSERT_EQ(im.height, 320);
  EXPECT_GT(regionStats(im, 0, 50, 600, 320).non_white, 0.25);  // ~500 disks
  for (int i = 0; i < 5; ++i)                                   // the five bands in the colour bar
    EXPECT_GT(countNear(im, viridis(i / 4.0), 602, 40, 700, 320, 6), 30) << "band " << i;
  // Moving disks (top band) and resting ones (bottom band) are both in the ground.
  EXPECT_GT(countNear(im, viridis(1.0), 0, 50, 600, 320, 6), 100);
  EXPECT_GT(countNear(im, viridis(0.0), 0, 50, 600, 320, 6), 100);
}
