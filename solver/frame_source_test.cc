#include "solver/frame_source.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace silmocap {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, named after it (deterministic, no clock).
fs::path TestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(::testing::TempDir()) /
                 (std::string("silmocap_seg_") + info->test_suite_name() + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Writes a w x h image filled with the RGB colour (r, g, b) (OpenCV writes
// BGR).
void WriteSolid(const fs::path& file, int w, int h, int r, int g, int b) {
  const cv::Mat bgr(h, w, CV_8UC3, cv::Scalar(b, g, r));
  ASSERT_TRUE(cv::imwrite(file.string(), bgr)) << file;
}

void WriteBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
}

TEST(FrameSource, ReadsFolderSortedByNameAsRgb) {
  const fs::path dir = TestDir();
  // Written out of order, with a non-image file and an upper-case extension.
  WriteSolid(dir / "002.png", 8, 6, 0, 0, 200);
  WriteSolid(dir / "000.png", 8, 6, 200, 0, 0);
  WriteSolid(dir / "001.bmp", 8, 6, 0, 200, 0);
  WriteSolid(dir / "003.PNG", 8, 6, 10, 20, 30);
  WriteBytes(dir / "notes.txt", "not an image");

  auto source = FrameSource::Open(dir.string());
  ASSERT_TRUE(source.ok()) << source.status().message();
  ImageRgb8 frame;
  const int expected_rgb[4][3] = {{200, 0, 0}, {0, 200, 0}, {0, 0, 200}, {10, 20, 30}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ((*source)->position(), i);
    auto more = (*source)->Next(&frame);
    ASSERT_TRUE(more.ok()) << more.status().message();
    ASSERT_TRUE(*more);
    ASSERT_EQ(frame.width, 8);
    ASSERT_EQ(frame.height, 6);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(frame.at(3, 2)[c], expected_rgb[i][c]) << i << " " << c;
  }
  auto end = (*source)->Next(&frame);
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(*end);

  ASSERT_TRUE((*source)->Rewind().ok());
  EXPECT_EQ((*source)->position(), 0);
  ASSERT_TRUE(*(*source)->Next(&frame));
  EXPECT_EQ(frame.at(0, 0)[0], 200);
  auto count = CountFrames(**source);
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(*count, 4);
  EXPECT_EQ((*source)->position(), 0);
}

TEST(FrameSource, MismatchedFrameSizeNamesTheFile) {
  const fs::path dir = TestDir();
  WriteSolid(dir / "000.png", 8, 6, 1, 2, 3);
  WriteSolid(dir / "001.png", 8, 6, 1, 2, 3);
  WriteSolid(dir / "002.png", 9, 6, 1, 2, 3);
  auto source = FrameSource::Open(dir.string());
  ASSERT_TRUE(source.ok());
  ImageRgb8 frame;
  ASSERT_TRUE(*(*source)->Next(&frame));
  ASSERT_TRUE(*(*source)->Next(&frame));
  auto bad = (*source)->Next(&frame);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("002.png"), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("9x6"), std::string::npos) << bad.status().message();
}

TEST(FrameSource, CorruptImageNamesTheFile) {
  const fs::path dir = TestDir();
  WriteSolid(dir / "000.png", 8, 6, 1, 2, 3);
  WriteBytes(dir / "001.png", std::string("\x89PNG\r\n\x1a\nthis is not a png body", 30));
  auto source = FrameSource::Open(dir.string());
  ASSERT_TRUE(source.ok());
  ImageRgb8 frame;
  ASSERT_TRUE(*(*source)->Next(&frame));
  auto bad = (*source)->Next(&frame);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(bad.status().message().find("001.png"), std::string::npos) << bad.status().message();
}

TEST(FrameSource, MissingPathIsNotFound) {
  const std::string path = (TestDir() / "does_not_exist.avi").string();
  auto source = FrameSource::Open(path);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().code(), StatusCode::kNotFound);
  EXPECT_NE(source.status().message().find(path), std::string::npos);
}

TEST(FrameSource, FolderWithoutImagesIsError) {
  const fs::path dir = TestDir();
  WriteBytes(dir / "readme.txt", "no frames here");
  auto source = FrameSource::Open(dir.string());
  ASSERT_FALSE(source.ok());
  EXPECT_NE(source.status().message().find(dir.string()), std::string::npos);
}

TEST(FrameSource, ZeroFrameVideoIsErrorNamingThePath) {
  const fs::path dir = TestDir();
  WriteBytes(dir / "empty.avi", "");
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage.push_back(static_cast<char>((i * 73 + 11) % 256));
  WriteBytes(dir / "garbage.avi", garbage);
  for (const char* name : {"empty.avi", "garbage.avi"}) {
    const std::string path = (dir / name).string();
    auto source = FrameSource::Open(path);
    ASSERT_FALSE(source.ok()) << name;
    EXPECT_EQ(source.status().code(), StatusCode::kDataLoss) << name;
    EXPECT_NE(source.status().message().find(path), std::string::npos) << source.status().message();
  }
}

TEST(FrameSource, CountsVideoFramesByReading) {
  const fs::path dir = TestDir();
  const std::string path = (dir / "seven.avi").string();
  {
    cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, {32, 24});
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 7; ++i) writer.write(cv::Mat(24, 32, CV_8UC3, cv::Scalar(30 * i, 0, 0)));
  }
  auto source = FrameSource::Open(path);
  ASSERT_TRUE(source.ok()) << source.status().message();
  auto count = CountFrames(**source);
  ASSERT_TRUE(count.ok()) << count.status().message();
  EXPECT_EQ(*count, 7);
  // After the count (which rewinds) the frames come again from the start, blue
  // growing (BGR input), i.e. the RGB frame's blue channel.
  ImageRgb8 frame;
  ASSERT_TRUE(*(*source)->Next(&frame));
  ASSERT_TRUE(*(*source)->Next(&frame));
  EXPECT_NEAR(frame.at(16, 12)[2], 30, 6);
  EXPECT_NEAR(frame.at(16, 12)[0], 0, 6);
}

TEST(FrameSource, RealClipDecodes) {
  // data/video/vtest_100_half.avi: the first 100 frames of OpenCV's vtest.avi
  // at 384x288 (data/video/SOURCES.md).
  const std::string path = std::string(SILMOCAP_SOURCE_DIR) + "/data/video/vtest_100_half.avi";
  auto source = FrameSource::Open(path);
  ASSERT_TRUE(source.ok()) << source.status().message();
  ImageRgb8 frame, first;
  int count = 0;
  while (true) {
    auto more = (*source)->Next(&frame);
    ASSERT_TRUE(more.ok()) << more.status().message();
    if (!*more) break;
    ASSERT_EQ(frame.width, 384);
    ASSERT_EQ(frame.height, 288);
    // Real content: not a constant image.
    const cv::Mat m(frame.height, frame.width, CV_8UC3, frame.pixels.data());
    cv::Scalar mean, stddev;
    cv::meanStdDev(m, mean, stddev);
    EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 10.0) << "frame " << count;
    if (count == 0) first = frame;
    ++count;
  }
  EXPECT_EQ(count, 100);
  ASSERT_TRUE((*source)->Rewind().ok());
  ASSERT_TRUE(*(*source)->Next(&frame));
  EXPECT_EQ(frame.pixels, first.pixels);
  EXPECT_NE((*source)->description().find("vtest_100_half.avi"), std::string::npos);
}

}  // namespace
}  // namespace silmocap
