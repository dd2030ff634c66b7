#include "core/image_io.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace silmocap {
namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "silmocap_image_io_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

ImageRgb8 Gradient(int w, int h) {
  ImageRgb8 img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.at(x, y)[0] = static_cast<uint8_t>(x * 7);
      img.at(x, y)[1] = static_cast<uint8_t>(y * 11);
      img.at(x, y)[2] = static_cast<uint8_t>((x + y) * 3);
    }
  }
  return img;
}

TEST(ImageIo, RgbRoundTripIsLossless) {
  const std::string path = TempPath("rgb.png");
  const ImageRgb8 img = Gradient(37, 23);
  ASSERT_TRUE(WritePng(path, img).ok());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  auto back = ReadImageRgb(path);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->width, 37);
  EXPECT_EQ(back->height, 23);
  EXPECT_EQ(back->pixels, img.pixels);
}

TEST(ImageIo, GrayRoundTripAndConversions) {
  const std::string path = TempPath("gray.png");
  ImageGray8 g(5, 4);
  for (size_t i = 0; i < g.pixels.size(); ++i) g.pixels[i] = static_cast<uint8_t>(i * 13);
  ASSERT_TRUE(WritePng(path, g).ok());
  auto back = ReadImageGray(path);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->pixels, g.pixels);
  // Gray read as RGB replicates the channel.
  auto rgb = ReadImageRgb(path);
  ASSERT_TRUE(rgb.ok());
  EXPECT_EQ(rgb->at(3, 2)[0], g.at(3, 2));
  EXPECT_EQ(rgb->at(3, 2)[1], g.at(3, 2));
  EXPECT_EQ(rgb->at(3, 2)[2], g.at(3, 2));
  // RGB read as gray uses luma weights.
  const std::string cpath = TempPath("colour.png");
  ImageRgb8 c(1, 1);
  c.pixels = {200, 100, 50};
  ASSERT_TRUE(WritePng(cpath, c).ok());
  auto cg = ReadImageGray(cpath);
  ASSERT_TRUE(cg.ok());
  EXPECT_EQ(cg->pixels[0], 124);  // 0.299*200 + 0.587*100 + 0.114*50 = 124.2
}

TEST(ImageIo, InfoReadsTheHeaderOnly) {
  const std::string path = TempPath("info.png");
  ASSERT_TRUE(WritePng(path, Gradient(37, 23)).ok());
  auto info = ReadImageInfo(path);
  ASSERT_TRUE(info.ok()) << info.status().message();
  EXPECT_EQ(info->width, 37);
  EXPECT_EQ(info->height, 23);
  EXPECT_EQ(info->channels, 3);
  EXPECT_EQ(info->bits_per_channel, 8);
  EXPECT_EQ(info->format, "png");
  EXPECT_EQ(ReadImageInfo(TempPath("no_such.png")).status().code(), StatusCode::kNotFound);
  const std::string text = TempPath("text.png");
  std::ofstream(text) << "not an image";
  auto bad = ReadImageInfo(text);
  EXPECT_EQ(bad.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(bad.status().message().find(text), std::string::npos);
}

TEST(ImageIo, MissingFileIsNotFoundAndNamed) {
  auto r = ReadImageRgb("/nonexistent/dir/x.png");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kNotFound);
  EXPECT_NE(r.status().message().find("/nonexistent/dir/x.png"), std::string::npos);
}

TEST(ImageIo, TruncatedPngIsDataLoss) {
  const std::string good = TempPath("big.png");
  ASSERT_TRUE(WritePng(good, Gradient(200, 150)).ok());
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 200u);
  const std::string bad = TempPath("truncated.png");
  {
    std::ofstream out(bad, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  auto r = ReadImageRgb(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(r.status().message().find("truncated.png"), std::string::npos);
}

// A real PNG whose IHDR declares `width` x `height` (the chunk's CRC recomputed, so only the size
// lies): what a hostile or broken file looks like to the header check.
std::string PngDeclaring(uint32_t width, uint32_t height) {
  const std::string good = TempPath("small_for_header.png");
  EXPECT_TRUE(WritePng(good, Gradient(20, 10)).ok());
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  for (int i = 0; i < 4; ++i) {
    bytes[16 + i] = static_cast<char>((width >> (24 - 8 * i)) & 0xff);
    bytes[20 + i] = static_cast<char>((height >> (24 - 8 * i)) & 0xff);
  }
  uint32_t crc = 0xffffffffu;  // CRC-32 (ISO 3309) over the chunk type and data, bytes 12..28
  for (int i = 12; i < 29; ++i) {
    crc ^= static_cast<uint8_t>(bytes[i]);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  crc ^= 0xffffffffu;
  for (int i = 0; i < 4; ++i) bytes[29 + i] = static_cast<char>((crc >> (24 - 8 * i)) & 0xff);
  return bytes;
}

TEST(ImageIo, HugeDeclaredSizeIsRejectedBeforeDecoding) {
  const std::string path = TempPath("huge_header.png");
  {
    std::ofstream out(path, std::ios::binary);
    out << PngDeclaring(16000, 16000);  // within the side limit, over the pixel limit
  }
  auto r = ReadImageRgb(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(r.status().message().find("more than the 67108864 pixels"), std::string::npos)
      << r.status().message();

  {
    std::ofstream out(path, std::ios::binary);
    out << PngDeclaring(8000, 8000);  // a legal size, but far more than ~200 bytes can hold
  }
  auto info = ReadImageInfo(path);
  ASSERT_FALSE(info.ok());
  EXPECT_NE(info.status().message().find("more than a"), std::string::npos)
      << info.status().message();
}

TEST(ImageIo, GarbageFileIsDataLoss) {
  const std::string bad = TempPath("garbage.png");
  {
    std::ofstream out(bad, std::ios::binary);
    out << "this is not an image at all";
  }
  auto r = ReadImageGray(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(r.status().message().find("garbage.png"), std::string::npos);
}

TEST(ImageIo, ReadsShippedJpegBackground) {
  std::string dir = std::string(SILMOCAP_SOURCE_DIR) + "/data/backgrounds";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no backgrounds";
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".jpg") continue;
    auto r = ReadImageRgb(e.path().string());
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_GT(r->width, 0);
    return;
  }
}

TEST(ImageIo, WriteRejectsEmptyImage) {
  Status s = WritePng(TempPath("empty.png"), ImageRgb8());
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
}

TEST(ImageIo, WriteToMissingDirectoryFailsWithPath) {
  Status s = WritePng("/nonexistent/dir/out.png", Gradient(2, 2));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/dir/out.png"), std::string::npos);
}

}  // namespace
}  // namespace silmocap
