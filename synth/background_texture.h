// Backgrounds of the synthetic renderer: a photograph scaled to cover the frame (centre crop),
// or a seeded procedural texture. One background per sequence (the camera is static).
#pragma once

#include <cstdint>
#include <string>

#include "core/image.h"
#include "core/status.h"

namespace silmocap {

// Scales `image` uniformly (bilinear) so it covers width x height, then crops the centre.
ImageRgb8 ResizeToCover(const ImageRgb8& image, int width, int height);

// A seeded, low-saturation texture (grey-beige value noise over two octaves with a darker floor
// band), so the saturated part colours of synth/shading.h stand out. Same seed -> same image.
ImageRgb8 ProceduralBackground(int width, int height, uint64_t seed);

// `spec` = "" or "procedural": ProceduralBackground; otherwise an image file (read via
// core/image_io.h, errors name the file) resized with ResizeToCover.
StatusOr<ImageRgb8> MakeBackground(const std::string& spec, int width, int height, uint64_t seed);

}  // namespace silmocap
