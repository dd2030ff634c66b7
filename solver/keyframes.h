// Key-frame selection and in-between interpolation (Sec. 3.4 and 4: key frames are reconstructed,
// the frames between are interpolated).
#pragma once

#include <string>
#include <vector>

#include "core/frame_records.h"
#include "core/status.h"

namespace silmocap {

enum class KeyframePolicy { kEvery, kList, kAuto };

struct KeyframeOptions {
  KeyframePolicy policy = KeyframePolicy::kEvery;
  int every = 5;          // kEvery: frames 0, k, 2k, ... and the last frame (k >= 1)
  std::vector<int> list;  // kList: explicit frame indices
  int auto_window = 5;    // kAuto: one key frame per window of this many frames (>= 1): the one
                          // with the lowest occlusion, ties broken by the best fit score
  Status Validate() const;
};

// Parses the CLI/config form: "every:K", "list:0,5,9" or "auto" / "auto:W".
StatusOr<KeyframeOptions> ParseKeyframeSpec(const std::string& spec);
std::string KeyframeSpecString(const KeyframeOptions& options);

enum class InterpolationMode { kLinear, kSlerp };
std::string_view InterpolationModeName(InterpolationMode m);  // "linear" | "slerp"
StatusOr<InterpolationMode> ParseInterpolationMode(std::string_view name);

}  // namespace silmocap
