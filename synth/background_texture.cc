#include "synth/background_texture.h"

#include <algorithm>
#include <cmath>

#include "core/image_io.h"
#include "synth/shading.h"

namespace silmocap {

ImageRgb8 ResizeToCover(const ImageRgb8& src, int width, int height) {
  ImageRgb8 out(width, height);
  if (src.empty()) return out;
  const double scale =
      std::max(static_cast<double>(width) / src.width, static_cast<double>(height) / src.height);
  // Source coordinate of output pixel centre (x + 0.5) after the centre crop.
  const double off_x = 0.5 * (src.width - width / scale);
  const double off_y = 0.5 * (src.height - height / scale);
  for (int y = 0; y < height; ++y) {
    const double sy = std::clamp(off_y + (y + 0.5) / scale - 0.5, 0.0, src.height - 1.0);
    const int y0 = static_cast<int>(sy);
    const int y1 = std::min(y0 + 1, src.height - 1);
    const double fy = sy - y0;
    for (int x = 0; x < width; ++x) {
      const double sx = std::clamp(off_x + (x + 0.5) / scale - 0.5, 0.0, src.width - 1.0);
      const int x0 = static_cast<int>(sx);
      const int x1 = std::min(x0 + 1, src.width - 1);
      const double fx = sx - x0;
      for (int c = 0; c < 3; ++c) {
        const double v = (1 - fy) * ((1 - fx) * src.at(x0, y0)[c] + fx * src.at(x1, y0)[c]) +
                         fy * ((1 - fx) * src.at(x0, y1)[c] + fx * src.at(x1, y1)[c]);
        out.at(x, y)[c] = static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
  return out;
}

namespace {

// Smooth value noise in [0, 1): hashed lattice values, smoothstep-interpolated.
double ValueNoise(double x, double y, uint64_t seed, uint64_t octave) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  auto lattice = [&](int64_t i, int64_t j) {
    return UniformFromHash(HashCounters(
        seed, octave, static_cast<uint64_t>(i) * 0x1F1F1F1Full, static_cast<uint64_t>(j)));
  };
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const double a = lattice(ix, iy), b = lattice(ix + 1, iy);
  const double c = lattice(ix, iy + 1), d = lattice(ix + 1, iy + 1);
  return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
}

}  // namespace

ImageRgb8 ProceduralBackground(int width, int height, uint64_t seed) {
  ImageRgb8 out(width, height);
  // A per-seed tint, kept close to grey (low saturation).
  const double tint_r = 0.95 + 0.1 * UniformFromHash(HashCounters(seed, 0, 0, 1));
  const double tint_b = 0.95 + 0.1 * UniformFromHash(HashCounters(seed, 0, 0, 2));
  for (int y = 0; y < height; ++y) {
    const double floor_band = y > 0.8 * height ? 0.8 : 1.0;
    for (int x = 0; x < width; ++x) {
      const double n = 0.65 * ValueNoise(x / 64.0, y / 64.0, seed, 1) +
                       0.35 * ValueNoise(x / 9.0, y / 9.0, seed, 2);
      const double v = (110.0 + 90.0 * n) * floor_band;
      uint8_t* p = out.at(x, y);
      p[0] = static_cast<uint8_t>(std::clamp(std::lround(v * tint_r), 0L, 255L));
      p[1] = static_cast<uint8_t>(std::clamp(std::lround(v * 0.97), 0L, 255L));
      p[2] = static_cast<uint8_t>(std::clamp(std::lround(v * tint_b * 0.9), 0L, 255L));
    }
  }
  return out;
}

StatusOr<ImageRgb8> MakeBackground(const std::string& spec, int width, int height, uint64_t seed) {
  if (width < 1 || height < 1) {
    return InvalidArgument("background size {}x{}: must be positive", width, height);
  }
  if (spec.empty() || spec == "procedural") return ProceduralBackground(width, height, seed);
  SILMOCAP_ASSIGN_OR_RETURN(ImageRgb8 photo, ReadImageRgb(spec));
  return ResizeToCover(photo, width, height);
}

}  // namespace silmocap
