#include "synth/shading.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace silmocap {

std::array<uint8_t, 3> PartColor(Segment s) {
  // Saturated mid-tones, each hue distinct, left/right limbs of the same kind in clearly different
  // hues (so part labels are recoverable by colour), none close to the greys, beiges, browns and
  // desaturated greens of the background photographs (data/backgrounds) and procedural texture.
  static constexpr std::array<std::array<uint8_t, 3>, kNumSegments> kColors = {{
      {220, 180, 30},  // head: gold
      {200, 40, 40},   // torso: red
      {40, 170, 60},   // left upper arm: green
      {30, 200, 190},  // left lower arm: cyan
      {60, 80, 220},   // right upper arm: blue
      {170, 60, 210},  // right lower arm: purple
      {240, 120, 20},  // left upper leg: orange
      {150, 210, 30},  // left lower leg: lime
      {220, 50, 150},  // right upper leg: magenta
      {30, 120, 170},  // right lower leg: steel blue
  }};
  return kColors[Index(s)];
}

glm::dvec3 LightDirectionCamera() { return glm::normalize(glm::dvec3(-0.35, 0.5, 0.8)); }

glm::dvec3 ShadeLambert(Segment s, const glm::dvec3& normal_camera) {
  const auto c = PartColor(s);
  const double lambert = std::max(0.0, glm::dot(normal_camera, LightDirectionCamera()));
  const double k = kAmbient + (1.0 - kAmbient) * lambert;
  return glm::dvec3(c[0] * k, c[1] * k, c[2] * k);
}

namespace {
uint64_t SplitMix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
}  // namespace

uint64_t HashCounters(uint64_t seed, uint64_t frame, uint64_t pixel, uint64_t stream) {
  uint64_t h = SplitMix(seed);
  h = SplitMix(h ^ frame);
  h = SplitMix(h ^ pixel);
  return SplitMix(h ^ stream);
}

double UniformFromHash(uint64_t h) {
  return (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

void GaussianPair(
    uint64_t seed, uint64_t frame, uint64_t pixel, uint64_t stream, double* n0, double* n1) {
  const double u1 = UniformFromHash(HashCounters(seed, frame, pixel, 2 * stream));
  const double u2 = UniformFromHash(HashCounters(seed, frame, pixel, 2 * stream + 1));
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * M_PI * u2;
  *n0 = r * std::cos(a);
  *n1 = r * std::sin(a);
}

double FlickerGain(uint64_t seed, int frame, double flicker) {
  if (flicker == 0.0) return 1.0;
  // Stream constant keeps the flicker draw independent of the per-pixel noise draws.
  const double u = UniformFromHash(
      HashCounters(seed, static_cast<uint64_t>(frame), 0xFFFFFFFFFFFFull, 0xF11C4E5ull));
  return 1.0 + flicker * (2.0 * u - 1.0);
}

}  // namespace silmocap
