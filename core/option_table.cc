#include "core/option_table.h"

#include <cmath>

namespace silmocap {

bool OptionRange::Contains(double v) const {
  if (std::isnan(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string OptionRange::Describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    return fmt::format("must be in {}{}, {}{}",
                       min_open ? "(" : "[",
                       OptionDoubleText(min),
                       OptionDoubleText(max),
                       max_open ? ")" : "]");
  }
  if (has_min) return fmt::format("must be {} {}", min_open ? ">" : ">=", OptionDoubleText(min));
  if (has_max) return fmt::format("must be {} {}", max_open ? "<" : "<=", OptionDoubleText(max));
  return "must be a number";
}

std::string OptionDoubleText(double v) { return fmt::format("{}", v); }

}  // namespace silmocap
