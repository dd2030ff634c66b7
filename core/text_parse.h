// Whole-string scalar parsing for CLI arguments, config values and file fields. One definition
// so that every entry point accepts the same spellings (callers add the key or flag and the
// value to their error messages).
#pragma once

#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace silmocap {

// An integer (optional leading '+', no spaces, no trailing characters) that fits in Int.
template <typename Int>
bool ParseInteger(std::string_view text, Int* out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  Int v{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size()) return false;
  *out = v;
  return true;
}

// A finite decimal number (e.g. "2", "-0.5", "1e-3"; not "nan", "inf" or "").
inline bool ParseFiniteDouble(std::string_view text, double* out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

// Exactly "true" or "false": one spelling everywhere, the one resolved configs write back.
inline bool ParseBoolean(std::string_view text, bool* out) {
  if (text == "true") {
    *out = true;
    return true;
  }
  if (text == "false") {
    *out = false;
    return true;
  }
  return false;
}

}  // namespace silmocap
