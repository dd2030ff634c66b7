// Cameras: scaled orthographic (the paper's assumption, Eq. 4) and pinhole perspective.
// Frames as in core/pose.h: camera x right, y up, z toward the camera; image pixels x right,
// y down.
#pragma once

#include <string_view>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/status.h"

namespace silmocap {

enum class CameraType { kOrthographic, kPerspective };
std::string_view CameraTypeName(CameraType t);  // "orthographic" | "perspective"
StatusOr<CameraType> ParseCameraType(std::string_view name);

struct Camera {
  CameraType type = CameraType::kOrthographic;
  int width_px = 640;
  int height_px = 480;
  // Pixel of the camera-frame origin's projection (orthographic) or of the optical axis
  // (perspective).
  glm::dvec2 principal_px{320.0, 240.0};
  // Orthographic: pixels per metre (the paper's s).
  double scale_px_per_m = 200.0;
  // Perspective: focal length in pixels.
  double focal_px = 800.0;
  // x_camera = camera_from_world_rotation * x_world + camera_from_world_translation.
  glm::dmat3 camera_from_world_rotation{1.0};
  glm::dvec3 camera_from_world_translation{0.0};

  glm::dvec3 CameraFromWorld(const glm::dvec3& x_world) const;
  // Pixel of a camera-frame point. For perspective, points must have z < 0 (in front).
  glm::dvec2 Project(const glm::dvec3& x_camera) const;
  // Pixels per metre at a camera-frame point (s for orthographic, f / depth for perspective).
  double LocalScale(const glm::dvec3& x_camera) const;
  // Primary ray through pixel (px, py) (continuous coordinates; pixel centres at +0.5), in the
  // camera frame: origin and unit direction. Orthographic rays start at z = +1000 m.
  void Ray(double px, double py, glm::dvec3* origin, glm::dvec3* direction) const;
  Status Validate() const;
};

}  // namespace silmocap
