#include "core/file_io.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace silmocap {

StatusOr<std::unique_ptr<AtomicFileWriter>> AtomicFileWriter::Open(const std::string& path) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) return NotFound("{}: cannot create ({})", tmp, std::strerror(errno));
  return std::unique_ptr<AtomicFileWriter>(new AtomicFileWriter(path, f));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(path_ + ".tmp", ec);
  }
}

Status AtomicFileWriter::Write(const std::string& text) {
  if (file_ == nullptr) return FailedPrecondition("{}: already committed", path_);
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    return Internal("{}: write failed ({})", path_ + ".tmp", std::strerror(errno));
  }
  return Status::Ok();
}

Status AtomicFileWriter::Commit() {
  if (file_ == nullptr) return FailedPrecondition("{}: already committed", path_);
  const bool flushed = std::fflush(file_) == 0;
  std::fclose(file_);
  file_ = nullptr;
  if (!flushed) return Internal("{}: flush failed", path_ + ".tmp");
  std::error_code ec;
  std::filesystem::rename(path_ + ".tmp", path_, ec);
  if (ec) return Internal("{}: rename failed ({})", path_, ec.message());
  committed_ = true;
  return Status::Ok();
}

Status WriteFileAtomic(const std::string& path, const std::string& contents) {
  SILMOCAP_ASSIGN_OR_RETURN(auto writer, AtomicFileWriter::Open(path));
  SILMOCAP_RETURN_IF_ERROR(writer->Write(contents));
  return writer->Commit();
}

StatusOr<std::string> ReadFileToString(const std::string& path, int64_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return NotFound("{}: no such file", path);
  if (!fs::is_regular_file(st)) return InvalidArgument("{}: not a regular file", path);
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) return NotFound("{}: cannot read its size ({})", path, ec.message());
  if (size > static_cast<uintmax_t>(max_bytes)) {
    return OutOfRange(
        "{}: {} bytes is more than the {} MiB this file may have", path, size, max_bytes >> 20);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound("{}: cannot open ({})", path, std::strerror(errno));
  std::string text;
  text.reserve(static_cast<size_t>(size));
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (static_cast<int64_t>(text.size()) > max_bytes) {
    return OutOfRange("{}: more than the {} MiB this file may have", path, max_bytes >> 20);
  }
  return text;
}

}  // namespace silmocap
