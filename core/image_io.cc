#include "core/image_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace silmocap {
namespace {

// Writes `channels`-channel 8-bit pixels to `path` via a temporary file and rename.
Status WritePngPixels(const std::string& path,
                      int width,
                      int height,
                      int channels,
                      const std::vector<uint8_t>& pixels) {
  if (width <= 0 || height <= 0) {
    return InvalidArgument("{}: cannot write an empty image ({}x{})", path, width, height);
  }
  if (pixels.size() != static_cast<size_t>(width) * height * channels) {
    return InvalidArgument("{}: image buffer has {} bytes, expected {}x{}x{}",
                           path,
                           pixels.size(),
                           width,
                           height,
                           channels);
  }
  const std::string tmp = path + ".tmp";
  // The format comes from the name "png", not from the temporary file's extension.
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
  if (!out) return Internal("{}: OpenImageIO has no PNG writer: {}", path, OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  if (!out->open(tmp, spec)) {
    return Internal("{}: cannot open for writing: {}", tmp, out->geterror());
  }
  const bool wrote = out->write_image(OIIO::TypeDesc::UINT8, pixels.data());
  const bool closed = out->close();
  if (!wrote || !closed) {
    const std::string err = out->geterror();
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return Internal("{}: write failed: {}", tmp, err);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Internal("{}: cannot rename from {}: {}", path, tmp, ec.message());
  }
  return Status::Ok();
}

struct RawImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<uint8_t> pixels;
};

// Opens `path` and checks its header against the limits (HOUSE_STYLE: before any pixel).
StatusOr<std::unique_ptr<OIIO::ImageInput>> OpenChecked(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return NotFound("{}: no such file", path);
  if (std::filesystem::is_directory(path, ec)) return DataLoss("{}: is a directory", path);
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) {
    return DataLoss("{}: not a readable image: {}", path, OIIO::geterror());
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.width > kMaxImageSidePx || spec.height < 1 ||
      spec.height > kMaxImageSidePx) {
    return DataLoss(
        "{}: image size {}x{} outside [1, {}]", path, spec.width, spec.height, kMaxImageSidePx);
  }
  if (spec.nchannels < 1 || spec.nchannels > kMaxImageChannels) {
    return DataLoss("{}: {} channels, must be in [1, {}]", path, spec.nchannels, kMaxImageChannels);
  }
  const int64_t pixels = int64_t{spec.width} * spec.height;
  if (pixels > kMaxImagePixels) {
    return DataLoss("{}: image size {}x{} is more than the {} pixels supported",
                    path,
                    spec.width,
                    spec.height,
                    kMaxImagePixels);
  }
  const uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  const int64_t bytes = pixels * spec.nchannels;
  if (!ec && bytes > static_cast<int64_t>(file_bytes) * kMaxImageBytesPerFileByte) {
    return DataLoss(
        "{}: the header declares {}x{}x{} ({} bytes of pixels), more than a {}-byte file can hold "
        "(at most {} per byte)",
        path,
        spec.width,
        spec.height,
        spec.nchannels,
        bytes,
        file_bytes,
        kMaxImageBytesPerFileByte);
  }
  return in;
}

// Opens, validates the header, then reads all channels as 8 bit.
StatusOr<RawImage> ReadRaw(const std::string& path) {
  SILMOCAP_ASSIGN_OR_RETURN(std::unique_ptr<OIIO::ImageInput> in, OpenChecked(path));
  const OIIO::ImageSpec& spec = in->spec();
  RawImage raw;
  raw.width = spec.width;
  raw.height = spec.height;
  raw.channels = spec.nchannels;
  raw.pixels.resize(static_cast<size_t>(raw.width) * raw.height * raw.channels);
  if (!in->read_image(0, 0, 0, raw.channels, OIIO::TypeDesc::UINT8, raw.pixels.data())) {
    return DataLoss("{}: corrupt or truncated image: {}", path, in->geterror());
  }
  in->close();
  return raw;
}

uint8_t Luma(uint8_t r, uint8_t g, uint8_t b) {
  return static_cast<uint8_t>(std::lround(0.299 * r + 0.587 * g + 0.114 * b));
}

}  // namespace

StatusOr<ImageInfo> ReadImageInfo(const std::string& path) {
  SILMOCAP_ASSIGN_OR_RETURN(std::unique_ptr<OIIO::ImageInput> in, OpenChecked(path));
  const OIIO::ImageSpec& spec = in->spec();
  ImageInfo info;
  info.width = spec.width;
  info.height = spec.height;
  info.channels = spec.nchannels;
  info.bits_per_channel = static_cast<int>(spec.format.size()) * 8;
  info.format = in->format_name();
  in->close();
  return info;
}

Status WritePng(const std::string& path, const ImageRgb8& image) {
  return WritePngPixels(path, image.width, image.height, 3, image.pixels);
}

Status WritePng(const std::string& path, const ImageGray8& image) {
  return WritePngPixels(path, image.width, image.height, 1, image.pixels);
}

StatusOr<ImageRgb8> ReadImageRgb(const std::string& path) {
  SILMOCAP_ASSIGN_OR_RETURN(RawImage raw, ReadRaw(path));
  ImageRgb8 img(raw.width, raw.height);
  const size_t n = static_cast<size_t>(raw.width) * raw.height;
  const int c = raw.channels;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* src = &raw.pixels[i * c];
    uint8_t* dst = &img.pixels[i * 3];
    if (c < 3) {  // gray or gray + alpha
      dst[0] = dst[1] = dst[2] = src[0];
    } else {  // RGB or RGBA: alpha dropped
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
  return img;
}

StatusOr<ImageGray8> ReadImageGray(const std::string& path) {
  SILMOCAP_ASSIGN_OR_RETURN(RawImage raw, ReadRaw(path));
  ImageGray8 img(raw.width, raw.height);
  const size_t n = static_cast<size_t>(raw.width) * raw.height;
  const int c = raw.channels;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* src = &raw.pixels[i * c];
    img.pixels[i] = c < 3 ? src[0] : Luma(src[0], src[1], src[2]);
  }
  return img;
}

}  // namespace silmocap
