#include "core/file_io.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace silmocap {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("silmocap_file_io_" + name)).string();
}

TEST(AtomicFileWriter, UncommittedWriterLeavesNoFile) {
  const std::string path = TempPath("atomic.txt");
  std::remove(path.c_str());
  {
    auto w = AtomicFileWriter::Open(path);
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE((*w)->WriteLine("half").ok());
  }
  EXPECT_FALSE(ReadFileToString(path).ok());
  EXPECT_FALSE(ReadFileToString(path + ".tmp").ok());
  auto w = AtomicFileWriter::Open(path);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE((*w)->WriteLine("whole").ok());
  ASSERT_TRUE((*w)->Commit().ok());
  EXPECT_EQ(ReadFileToString(path).value(), "whole\n");
  EXPECT_FALSE((*w)->Commit().ok());
  std::remove(path.c_str());
}

TEST(ReadFileToString, RejectsWhatIsNotARegularFileNamingIt) {
  const StatusOr<std::string> device = ReadFileToString("/dev/zero");
  ASSERT_FALSE(device.ok());
  EXPECT_EQ(device.status().message(), "/dev/zero: not a regular file");
  const std::string dir = TempPath("dir");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(ReadFileToString(dir).status().message(), dir + ": not a regular file");
  EXPECT_EQ(ReadFileToString(TempPath("absent")).status().code(), StatusCode::kNotFound);
}

TEST(ReadFileToString, CapsTheSizeNamingTheLimit) {
  const std::string path = TempPath("big.txt");
  ASSERT_TRUE(WriteFileAtomic(path, std::string(3 << 20, 'x')).ok());
  EXPECT_TRUE(ReadFileToString(path).ok());
  const StatusOr<std::string> capped = ReadFileToString(path, int64_t{2} << 20);
  ASSERT_FALSE(capped.ok());
  EXPECT_EQ(capped.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(capped.status().message().find("more than the 2 MiB"), std::string::npos)
      << capped.status().message();
  std::remove(path.c_str());
}

}  // namespace
}  // namespace silmocap
