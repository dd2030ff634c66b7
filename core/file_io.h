// Whole-file reads with a size limit, and writes that never leave a half-written file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "core/status.h"

namespace silmocap {

// The largest file ReadFileToString reads unless told otherwise: every text file the project
// reads (configs, inputs, BVH clips, JSON records) is far smaller; a larger one is a mistake
// (or /dev/zero) and must not be read into memory.
inline constexpr int64_t kDefaultMaxFileBytes = int64_t{256} << 20;  // 256 MiB

// Writes a text file to `path.tmp` and renames it to `path` on Commit(), so that a crash never
// leaves a half-written result file. Destroying an uncommitted writer removes the temporary file.
class AtomicFileWriter {
 public:
  static StatusOr<std::unique_ptr<AtomicFileWriter>> Open(const std::string& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  Status Write(const std::string& text);
  Status WriteLine(const std::string& line) { return Write(line + "\n"); }
  Status Commit();

 private:
  AtomicFileWriter(std::string path, std::FILE* file) : path_(std::move(path)), file_(file) {}
  std::string path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Writes a whole file atomically (temporary file, then rename).
Status WriteFileAtomic(const std::string& path, const std::string& contents);

// Reads a whole regular file. Errors: missing (kNotFound), not a regular file (a directory, a
// device such as /dev/zero, a pipe), or larger than `max_bytes` (kOutOfRange, naming the limit).
StatusOr<std::string> ReadFileToString(const std::string& path,
                                       int64_t max_bytes = kDefaultMaxFileBytes);

}  // namespace silmocap
