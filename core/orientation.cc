#include "core/orientation.h"

#include <array>
#include <cmath>

namespace silmocap {
namespace {
constexpr std::array<std::string_view, kNumOrientations> kNames = {
    "left", "right", "backward-left", "backward-right", "forward-left", "forward-right"};
constexpr double kProfileHalfWidth = 22.5;
}  // namespace

std::string_view OrientationName(BodyOrientation o) { return kNames[static_cast<int>(o)]; }

StatusOr<BodyOrientation> ParseOrientation(std::string_view name) {
  for (int i = 0; i < kNumOrientations; ++i) {
    if (kNames[i] == name) return static_cast<BodyOrientation>(i);
  }
  return InvalidArgument(
      "orientation '{}': must be one of left, right, backward-left, backward-right, "
      "forward-left, forward-right",
      name);
}

double WrapDeg180(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w <= -180.0) w += 360.0;
  if (w > 180.0) w -= 360.0;
  return w;
}

BodyOrientation OrientationFromYaw(double yaw_deg) {
  const double y = WrapDeg180(yaw_deg);
  if (y >= 90.0 - kProfileHalfWidth && y <= 90.0 + kProfileHalfWidth)
    return BodyOrientation::kRight;
  if (y <= -90.0 + kProfileHalfWidth && y >= -90.0 - kProfileHalfWidth)
    return BodyOrientation::kLeft;
  if (y >= 0.0 && y < 90.0) return BodyOrientation::kForwardRight;
  if (y > 90.0) return BodyOrientation::kBackwardRight;
  if (y < 0.0 && y > -90.0) return BodyOrientation::kForwardLeft;
  return BodyOrientation::kBackwardLeft;
}

void OrientationYawRange(BodyOrientation o, double* min_deg, double* max_deg) {
  switch (o) {
    case BodyOrientation::kForwardRight:
      *min_deg = 0.0;
      *max_deg = 90.0 - kProfileHalfWidth;
      break;
    case BodyOrientation::kRight:
      *min_deg = 90.0 - kProfileHalfWidth;
      *max_deg = 90.0 + kProfileHalfWidth;
      break;
    case BodyOrientation::kBackwardRight:
      *min_deg = 90.0 + kProfileHalfWidth;
      *max_deg = 180.0;
      break;
    case BodyOrientation::kBackwardLeft:
      *min_deg = -180.0;
      *max_deg = -90.0 - kProfileHalfWidth;
      break;
    case BodyOrientation::kLeft:
      *min_deg = -90.0 - kProfileHalfWidth;
      *max_deg = -90.0 + kProfileHalfWidth;
      break;
    case BodyOrientation::kForwardLeft:
      *min_deg = -90.0 + kProfileHalfWidth;
      *max_deg = 0.0;
      break;
  }
}

bool FacesCamera(BodyOrientation o) {
  return o == BodyOrientation::kForwardLeft || o == BodyOrientation::kForwardRight;
}

}  // namespace silmocap
