#include "core/camera.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace silmocap {

std::string_view CameraTypeName(CameraType t) {
  return t == CameraType::kOrthographic ? "orthographic" : "perspective";
}

StatusOr<CameraType> ParseCameraType(std::string_view name) {
  if (name == "orthographic") return CameraType::kOrthographic;
  if (name == "perspective") return CameraType::kPerspective;
  return InvalidArgument("camera '{}': must be orthographic or perspective", name);
}

glm::dvec3 Camera::CameraFromWorld(const glm::dvec3& x_world) const {
  return camera_from_world_rotation * x_world + camera_from_world_translation;
}

glm::dvec2 Camera::Project(const glm::dvec3& x) const {
  if (type == CameraType::kOrthographic) {
    return {principal_px.x + scale_px_per_m * x.x, principal_px.y - scale_px_per_m * x.y};
  }
  const double depth = -x.z;
  return {principal_px.x + focal_px * x.x / depth, principal_px.y - focal_px * x.y / depth};
}

double Camera::LocalScale(const glm::dvec3& x) const {
  if (type == CameraType::kOrthographic) return scale_px_per_m;
  return focal_px / (-x.z);
}

void Camera::Ray(double px, double py, glm::dvec3* origin, glm::dvec3* direction) const {
  if (type == CameraType::kOrthographic) {
    *origin = glm::dvec3(
        (px - principal_px.x) / scale_px_per_m, (principal_px.y - py) / scale_px_per_m, 1000.0);
    *direction = glm::dvec3(0, 0, -1);
    return;
  }
  *origin = glm::dvec3(0.0);
  *direction = glm::normalize(
      glm::dvec3((px - principal_px.x) / focal_px, (principal_px.y - py) / focal_px, -1.0));
}

Status Camera::Validate() const {
  if (width_px <= 0 || height_px <= 0 || width_px > 16384 || height_px > 16384) {
    return InvalidArgument(
        "camera size {}x{}: width and height must be in [1, 16384]", width_px, height_px);
  }
  if (type == CameraType::kOrthographic && !(scale_px_per_m > 0.0)) {
    return InvalidArgument("camera.scale_px_per_m = {}: must be > 0", scale_px_per_m);
  }
  if (type == CameraType::kPerspective && !(focal_px > 0.0)) {
    return InvalidArgument("camera.focal_px = {}: must be > 0", focal_px);
  }
  return Status::Ok();
}

}  // namespace silmocap
