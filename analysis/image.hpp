#pragma once
// Images as plain RGB arrays: capturing a VTK window, tiling, writing and reading PNG files, and
// the pixel statistics the tests (and the commands' own sanity checks) use.
#include <cstdint>
#include <string>
#include <vector>

class vtkRenderWindow;

namespace regolith::analysis {

// Rows top to bottom (as in the PNG file), 3 bytes per pixel.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* at(int x, int y) const {
    return &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
  }
  std::uint8_t* at(int x, int y) { return &rgb[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

RgbImage blankImage(int width, int height, std::uint8_t grey = 255);

// Renders the (off-screen) window and reads its pixels back.
RgbImage captureWindow(vtkRenderWindow* window);

// Places `tile` with its top-left corner at (x, y) in `canvas` (clipped).
void paste(RgbImage& canvas, const RgbImage& tile, int x, int y);

// Tiles images in a grid of `columns` (row-major), each cell the size of the largest image.
RgbImage tileImages(const std::vector<RgbImage>& images, int columns);

// Written with VTK's vtkPNGWriter, to a temporary name then renamed.
void writePng(const std::string& path, const RgbImage& image);
RgbImage readPng(const std::string& path);  // throws std::runtime_error

// Statistics of the rectangle [x0, x1) x [y0, y1) (clipped to the image).
struct RegionStats {
  std::size_t pixels = 0;
  double non_white = 0;      // fraction of pixels that are not near-white
  double saturated = 0;      // fraction with max-min channel difference > 40 (coloured, not grey)
  int distinct_colours = 0;  // distinct RGB values, quantised to 4 bits a channel
};
RegionStats regionStats(const RgbImage& image, int x0, int y0, int x1, int y1);

}  // namespace regolith::analysis
