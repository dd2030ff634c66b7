// Plain image containers for module APIs (OpenCV and OpenImageIO stay inside the modules' .cc
// files). Row-major, tightly packed, top row first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace silmocap {

// 8-bit RGB image.
struct ImageRgb8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width * height * 3 bytes, R G B

  ImageRgb8() = default;
  ImageRgb8(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 3, 0) {}
  uint8_t* at(int x, int y) { return &pixels[(static_cast<size_t>(y) * width + x) * 3]; }
  const uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<size_t>(y) * width + x) * 3];
  }
  bool empty() const { return width == 0 || height == 0; }
};

// 8-bit single-channel image: masks (0 or 255) and part labels (0 = background, 1..10 =
// Segment index + 1).
struct ImageGray8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width * height bytes

  ImageGray8() = default;
  ImageGray8(int w, int h, uint8_t fill = 0)
      : width(w), height(h), pixels(static_cast<size_t>(w) * h, fill) {}
  uint8_t& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  uint8_t at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
  bool empty() const { return width == 0 || height == 0; }
};

}  // namespace silmocap
