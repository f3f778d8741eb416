#include "analysis/image.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

namespace regolith::analysis {

RgbImage blankImage(int width, int height, std::uint8_t grey) {
  RgbImage im;
  im.width = width;
  im.height = height;
  im.rgb.assign(static_cast<std::size_t>(width) * height * 3, grey);
  return im;
}

namespace {
// VTK images start at the bottom row; ours at the top.
RgbImage fromVtk(vtkImageData* data) {
  int dims[3];
  data->GetDimensions(dims);
  const int nc = data->GetNumberOfScalarComponents();
  RgbImage im = blankImage(dims[0], dims[1]);
  auto* p = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const unsigned char* s =
          p + static_cast<std::size_t>(nc) * (static_cast<std::size_t>(y) * dims[0] + x);
      std::uint8_t* d = im.at(x, dims[1] - 1 - y);
      for (int k = 0; k < 3; ++k) d[k] = s[nc >= 3 ? k : 0];
    }
  return im;
}
}  // namespace

RgbImage captureWindow(vtkRenderWindow* window) {
  // Charts settle their layout over a frame or two; grab a settled frame, not a re-render.
  window->Render();
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ShouldRerenderOff();
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  return fromVtk(grab->GetOutput());
}

void paste(RgbImage& canvas, const RgbImage& tile, int x, int y) {
  for (int j = 0; j < tile.height; ++j) {
    const int cy = y + j;
    if (cy < 0 || cy >= canvas.height) continue;
    for (int i = 0; i < tile.width; ++i) {
      const int cx = x + i;
      if (cx < 0 || cx >= canvas.width) continue;
      std::copy_n(tile.at(i, j), 3, canvas.at(cx, cy));
    }
  }
}

RgbImage tileImages(const std::vector<RgbImage>& images, int columns) {
  if (images.empty()) return blankImage(1, 1);
  columns = std::max(1, std::min<int>(columns, static_cast<int>(images.size())));
  int cw = 0, ch = 0;
  for (const auto& im : images) {
    cw = std::max(cw, im.width);
    ch = std::max(ch, im.height);
  }
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  RgbImage canvas = blankImage(cw * columns, ch * rows);
  for (std::size_t k = 0; k < images.size(); ++k)
    paste(canvas, images[k], static_cast<int>(k % columns) * cw,
          static_cast<int>(k / columns) * ch);
  return canvas;
}

void writePng(const std::string& path, const RgbImage& image) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)
    std::copy_n(image.at(0, image.height - 1 - y), 3 * static_cast<std::size_t>(image.width),
                p + 3 * static_cast<std::size_t>(y) * image.width);
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(data);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(tmp))
    throw std::runtime_error(path + ": cannot write PNG");
  std::filesystem::rename(tmp, path);
}

RgbImage readPng(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) throw std::runtime_error(path + ": not a PNG file");
  reader->SetFileName(path.c_str());
  reader->Update();
  return fromVtk(reader->GetOutput());
}

RegionStats regionStats(const RgbImage& image, int x0, int y0, int x1, int y1) {
  RegionStats s;
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  x1 = std::min(image.width, x1);
  y1 = std::min(image.height, y1);
  std::set<int> colours;
  std::size_t non_white = 0, saturated = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = image.at(x, y);
      ++s.pixels;
      if (std::min({p[0], p[1], p[2]}) < 235) ++non_white;
      if (std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 40) ++saturated;
      colours.insert((p[0] >> 4) << 8 | (p[1] >> 4) << 4 | (p[2] >> 4));
    }
  if (s.pixels > 0) {
    s.non_white = static_cast<double>(non_white) / s.pixels;
    s.saturated = static_cast<double>(saturated) / s.pixels;
  }
  s.distinct_colours = static_cast<int>(colours.size());
  return s;
}

}  // namespace regolith::analysis
