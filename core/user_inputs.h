// The inputs the paper asks of a user (Sec. 3, 3.4 and 4), and their file format.
//
// Per key frame: the body orientation (one of the six classes of Sec. 3.4), per segment the
// foreshortening (depth) direction, and 2D joint positions for highly occluded parts. Orientation
// and directions are stated only where they change and stay in effect until restated; joint
// positions apply to the one key frame they are given on.
//
// File format (YAML; the CLI's `solve --inputs FILE`):
//
//   # frames are indices into the solved input (0-based)
//   keyframes:
//     - frame: 0
//       orientation: forward-left          # left | right | backward-left | backward-right |
//                                          # forward-left | forward-right
//       directions:                        # segment: toward | away  (the distal end moves
//         left_upper_arm: toward           #   toward or away from the camera)
//         right_lower_leg: away
//       joints:                            # joint: [x, y] in pixels (x right, y down)
//         left_wrist: [312.5, 200.0]
//     - frame: 12
//       directions: {left_upper_arm: away}
//
// Defaults when nothing has been stated yet: orientation forward-left, every direction "toward"
// (the head has no direction of its own: it follows the torso).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/body_model.h"
#include "core/orientation.h"
#include "core/status.h"

namespace silmocap {

// Foreshortening direction of a segment: does its distal end come toward the camera or go away?
enum class DepthDirection { kToward, kAway };
std::string_view DepthDirectionName(DepthDirection d);  // "toward" | "away"
StatusOr<DepthDirection> ParseDepthDirection(std::string_view name);

// The largest |x| or |y| of a user's joint (pixels): far beyond any frame the loaders accept, so
// only a typo or a hostile file reaches it. The solve checks joints against the image itself.
inline constexpr double kMaxUserPixel = 1e5;

struct KeyframeInput {
  int frame = 0;
  std::optional<BodyOrientation> orientation;
  std::array<std::optional<DepthDirection>, kNumSegments> direction{};
  std::map<Joint, glm::dvec2> joints_px;

  // Number of user inputs this entry represents (Sec. 4 counting: one per stated orientation,
  // direction and joint).
  int CountInputs() const;
};

// The effective inputs at one frame after carrying stated values forward.
struct EffectiveInputs {
  BodyOrientation orientation = BodyOrientation::kForwardLeft;
  std::array<DepthDirection, kNumSegments> direction{};  // all kToward by default
  std::map<Joint, glm::dvec2> joints_px;                 // only those given on this frame
};

class UserInputs {
 public:
  // Entries are kept sorted by frame; adding a frame twice merges the entries (later wins).
  void Add(const KeyframeInput& entry);
  const std::vector<KeyframeInput>& entries() const { return entries_; }
  // Values in effect at `frame`: the last stated orientation/direction at or before it.
  EffectiveInputs At(int frame) const;
  // The orientation last stated at or before `frame`; none when none was stated yet (At() then
  // reports the default class, which the 2D fit must not take for a statement).
  std::optional<BodyOrientation> OrientationAt(int frame) const;
  int CountInputs() const;

  // YAML I/O. Parse errors name the file, line and key, e.g.
  // "inputs.yaml:7: keyframes[1].directions.left_arm: unknown segment".
  static StatusOr<UserInputs> FromYamlString(const std::string& text, const std::string& where);
  static StatusOr<UserInputs> ReadYaml(const std::string& path);
  std::string ToYamlString() const;
  Status WriteYaml(const std::string& path) const;  // atomic

 private:
  std::vector<KeyframeInput> entries_;
};

}  // namespace silmocap
