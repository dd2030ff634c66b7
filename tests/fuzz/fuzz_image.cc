// libFuzzer target: PNG/JPEG frames through the project's image loading (core/image_io.h). The
// loader reads files (OpenImageIO picks the decoder from the content), so each input is written
// to a per-process temporary file, then read as RGB, as gray, and its header alone.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/silmocap_fuzz_image_" + std::to_string(getpid()) + ".png";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  const bool written = std::fwrite(data, 1, size, f) == size;
  std::fclose(f);
  if (!written) return 0;
  (void)silmocap::ReadImageInfo(path);
  (void)silmocap::ReadImageRgb(path);
  (void)silmocap::ReadImageGray(path);
  return 0;
}
