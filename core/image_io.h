// PNG/JPEG reading and writing for the module-level image types (core/image.h). OpenImageIO
// stays inside image_io.cc.
//
// Writes are atomic: the image goes to "<path>.tmp" and is renamed onto `path` only when
// complete, so a crash or a full disk never leaves a half-written PNG that a later stage would
// read as a corrupt frame.
//
// Reads treat files as untrusted (HOUSE_STYLE.md): width, height and channel count are checked
// after opening and before any pixel is read (OpenImageIO 2.4 enforces few limits itself).
#pragma once

#include <cstdint>
#include <string>

#include "core/image.h"
#include "core/status.h"

namespace silmocap {

// Limits accepted by the readers.
inline constexpr int kMaxImageSidePx = 16384;  // width and height in [1, kMaxImageSidePx]
inline constexpr int kMaxImageChannels = 4;    // channel count in [1, kMaxImageChannels]
// At most 8192 x 8192 pixels (256 MiB as 8-bit RGBA): a frame of this project is far smaller.
inline constexpr int64_t kMaxImagePixels = int64_t{8192} * 8192;
// The 8-bit pixel bytes a header may declare per byte of its file. Deflate (PNG) cannot exceed
// about 1032:1 and a flat JPEG stays below a few hundred to one, so a larger ratio is a header
// that lies (a 100-byte file declaring 8192 x 8192 would otherwise allocate 256 MiB before the
// first pixel fails to decode).
inline constexpr int64_t kMaxImageBytesPerFileByte = 2000;

// Writes an 8-bit PNG (the format is always PNG, whatever `path`'s extension). Fails with
// kInvalidArgument for an empty or inconsistent image and kInternal when the file cannot be
// written; the message names `path`.
Status WritePng(const std::string& path, const ImageRgb8& image);
Status WritePng(const std::string& path, const ImageGray8& image);

// What an image file's header says, read without decoding any pixel.
struct ImageInfo {
  int width = 0;
  int height = 0;
  int channels = 0;          // 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA
  int bits_per_channel = 0;  // 8, 16, 32, ...
  std::string format;        // OpenImageIO's format name: "png", "jpeg", "bmp", ...
};
// Opens `path` and reads its header only. kNotFound for a missing file; kDataLoss for a file no
// image reader accepts or whose size or channel count is outside the limits above; the message
// names the file.
StatusOr<ImageInfo> ReadImageInfo(const std::string& path);

// Reads any format OpenImageIO knows (PNG, JPEG, ...) as 8-bit RGB: gray is replicated to three
// channels, alpha is dropped. kNotFound for a missing file; kDataLoss for a corrupt or truncated
// file or one outside the limits above; the message names the file.
StatusOr<ImageRgb8> ReadImageRgb(const std::string& path);
// As ReadImageRgb but as 8-bit gray: colour is converted with Rec. 601 luma weights
// (0.299 R + 0.587 G + 0.114 B, rounded), alpha is dropped.
StatusOr<ImageGray8> ReadImageGray(const std::string& path);

}  // namespace silmocap
