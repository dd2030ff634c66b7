// The six body orientation classes of Sec. 3.4, which the user gives per key frame.
//
// Yaw bins (torso yaw as defined in core/pose.h: 0 = facing the camera, +90 = facing image
// right, +/-180 = back to the camera). The paper names the classes but not their extent; we make
// the two profile classes 45 degrees wide and the four oblique classes 67.5 degrees wide:
//   forward-right   yaw in [0, 67.5)          right   yaw in [67.5, 112.5]
//   backward-right  yaw in (112.5, 180]       left    yaw in [-112.5, -67.5]
//   backward-left   yaw in (-180, -112.5)     forward-left yaw in (-67.5, 0)
// "right" means the performer faces toward the image's right side.
#pragma once

#include <string_view>

#include "core/status.h"

namespace silmocap {

enum class BodyOrientation {
  kLeft = 0,
  kRight,
  kBackwardLeft,
  kBackwardRight,
  kForwardLeft,
  kForwardRight,
};
inline constexpr int kNumOrientations = 6;

// "left", "right", "backward-left", "backward-right", "forward-left", "forward-right".
std::string_view OrientationName(BodyOrientation o);
StatusOr<BodyOrientation> ParseOrientation(std::string_view name);
// The class of a torso yaw (degrees, any range; wrapped to (-180, 180]).
BodyOrientation OrientationFromYaw(double yaw_deg);
// Bin bounds of a class: yaw in [min, max] (degrees).
void OrientationYawRange(BodyOrientation o, double* min_deg, double* max_deg);
// True when the performer's front faces the camera half-space (|yaw| < 90) at the class centre.
bool FacesCamera(BodyOrientation o);
// Wraps an angle to (-180, 180].
double WrapDeg180(double deg);

}  // namespace silmocap
