// Status and StatusOr: error values for everything that can fail on external input (files,
// configs, CLI arguments, images, videos). In the style of Ceres' `IsValid(&error)` and absl:
// functions never abort on user data; they return a Status whose message names the file, line,
// key or value at fault. Programmer invariants use SILMOCAP_CHECK instead.
#pragma once

#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include <fmt/format.h>

namespace silmocap {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // a bad option value, CLI argument or config key
  kNotFound,         // a missing file or key
  kDataLoss,         // a corrupt or malformed file (BVH, image, video, JSON, YAML)
  kFailedPrecondition,
  kOutOfRange,  // e.g. a frame range outside the clip
  kInternal,    // a third-party library failed in a way the input does not explain
};

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }
  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // "message" for an error, "OK" otherwise.
  std::string ToString() const { return ok() ? std::string("OK") : message_; }

  // Returns a copy whose message is "context: message" (for adding a file name or key path).
  Status WithContext(const std::string& context) const {
    if (ok()) return *this;
    return Status(code_, context + ": " + message_);
  }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

template <typename... Args>
Status InvalidArgument(fmt::format_string<Args...> f, Args&&... args) {
  return Status(StatusCode::kInvalidArgument, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
Status NotFound(fmt::format_string<Args...> f, Args&&... args) {
  return Status(StatusCode::kNotFound, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
Status DataLoss(fmt::format_string<Args...> f, Args&&... args) {
  return Status(StatusCode::kDataLoss, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
Status OutOfRange(fmt::format_string<Args...> f, Args&&... args) {
  return Status(StatusCode::kOutOfRange, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
Status FailedPrecondition(fmt::format_string<Args...> f, Args&&... args) {
  return Status(StatusCode::kFailedPrecondition, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
Status Internal(fmt::format_string<Args...> f, Args&&... args) {
  return Status(StatusCode::kInternal, fmt::format(f, std::forward<Args>(args)...));
}

// A value or an error Status.
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(T value) : value_(std::move(value)) {}         // NOLINT: implicit by design
  StatusOr(Status status) : status_(std::move(status)) {  // NOLINT: implicit by design
    if (status_.ok()) status_ = Internal("StatusOr constructed from an OK Status without value");
  }

  bool ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }

 private:
  Status status_;
  std::optional<T> value_;
};

[[noreturn]] void CheckFailed(const char* file, int line, const char* condition);

}  // namespace silmocap

// Programmer invariants only (never user data): prints file:line and the condition, then aborts.
#define SILMOCAP_CHECK(condition)                                              \
  do {                                                                         \
    if (!(condition)) ::silmocap::CheckFailed(__FILE__, __LINE__, #condition); \
  } while (false)

// Propagates an error Status from an expression returning Status.
#define SILMOCAP_RETURN_IF_ERROR(expr)                   \
  do {                                                   \
    ::silmocap::Status silmocap_status_ = (expr);        \
    if (!silmocap_status_.ok()) return silmocap_status_; \
  } while (false)

#define SILMOCAP_CONCAT_INNER_(a, b) a##b
#define SILMOCAP_CONCAT_(a, b) SILMOCAP_CONCAT_INNER_(a, b)
// `SILMOCAP_ASSIGN_OR_RETURN(auto x, F());` declares x from a StatusOr or returns its error.
#define SILMOCAP_ASSIGN_OR_RETURN(lhs, expr) \
  SILMOCAP_ASSIGN_OR_RETURN_IMPL_(SILMOCAP_CONCAT_(silmocap_statusor_, __LINE__), lhs, expr)
// NOLINTBEGIN(bugprone-macro-parentheses): `lhs` is a declaration and `expr` an argument list
// position; neither may be parenthesised.
#define SILMOCAP_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                                    \
  if (!tmp.ok()) return tmp.status();                   \
  lhs = std::move(tmp).value()
// NOLINTEND(bugprone-macro-parentheses)
