// Pose representations of the 10-cylinder model.
//
// Coordinate frames. Camera coordinates: x right, y up, z toward the camera (right-handed; the
// camera looks along -z). World coordinates (motion clips): y up, metres. Image coordinates:
// pixels, x right, y down, origin at the top-left pixel corner.
//
// Angles. A segment's direction is given by two angles measured in the camera frame, exactly
// the quantities the paper's 2D stage measures (Sec. 3.3):
//   angle_deg  image-plane angle of the projected segment, 0 = image right, 90 = up,
//              counter-clockwise as seen by the viewer (Table 1(c)'s convention);
//   tilt_deg   out-of-plane angle in [-90, 90]: positive when the distal end is nearer the camera.
// direction = (cos(tilt) cos(angle), cos(tilt) sin(angle), sin(tilt)); the foreshortening ratio
// (projected / true length under orthographic projection) is cos(tilt).
#pragma once

#include <array>

#include <glm/vec3.hpp>

#include "core/body_model.h"

namespace silmocap {

// The paper's 23 degrees of freedom (Sec. 3.1), in camera coordinates.
//   [0..2]   pelvis position (m, camera frame)                              3 DOF global position
//   [3]      head angle_deg (the head shares the torso's tilt)              1 DOF head
//   [4..6]   torso angle_deg, tilt_deg, yaw_deg                             3 DOF torso
//   [7..22]  angle_deg, tilt_deg of each limb segment in kLimbSegments order 8 x 2 DOF
// Torso yaw: rotation of the body about its own long axis, 0 = facing the camera, positive =
// counter-clockwise seen from above (the facing direction turns toward image right).
struct PoseParams {
  static constexpr int kSize = 23;
  std::array<double, kSize> v{};

  glm::dvec3 pelvis() const { return {v[0], v[1], v[2]}; }
  void set_pelvis(const glm::dvec3& p) {
    v[0] = p.x;
    v[1] = p.y;
    v[2] = p.z;
  }
  double& head_angle_deg() { return v[3]; }
  double head_angle_deg() const { return v[3]; }
  double& torso_angle_deg() { return v[4]; }
  double torso_angle_deg() const { return v[4]; }
  double& torso_tilt_deg() { return v[5]; }
  double torso_tilt_deg() const { return v[5]; }
  double& torso_yaw_deg() { return v[6]; }
  double torso_yaw_deg() const { return v[6]; }
  // angle_deg / tilt_deg of any segment (the head's tilt is the torso's).
  double angle_deg(Segment s) const;
  double tilt_deg(Segment s) const;
  void set_angle_deg(Segment s, double angle_deg);
  // Not allowed for the head (it has no tilt of its own).
  void set_tilt_deg(Segment s, double tilt_deg);

  // Names of the 23 entries ("pelvis_x", ..., "left_upper_arm.angle_deg", ...).
  static std::array<const char*, kSize> Names();
};

// A pose as unit directions: the common currency between motion clips (world frame), the
// renderer and the metrics. Lossless to and from PoseParams given a frame.
struct SkeletonPose {
  glm::dvec3 pelvis{0.0};
  // Unit direction of each segment from its proximal to its distal joint, indexed by Segment.
  std::array<glm::dvec3, kNumSegments> direction{};
  // Unit vector toward the performer's left, perpendicular to the torso direction.
  glm::dvec3 torso_left{1.0, 0.0, 0.0};
};

// Unit direction of a segment from its two angles (see the file comment).
glm::dvec3 DirectionFromAngles(double angle_deg, double tilt_deg);
// Inverse of DirectionFromAngles; angle in [0, 360), tilt in [-90, 90]. `d` need not be unit.
void AnglesFromDirection(const glm::dvec3& d, double* angle_deg, double* tilt_deg);

// Torso left axis for a torso direction and yaw (the definition of torso yaw): take the upright
// body with left = (cos yaw, 0, -sin yaw) and rotate it by the smallest rotation taking +y to
// `torso_dir`.
glm::dvec3 TorsoLeftFromYaw(const glm::dvec3& torso_dir, double yaw_deg);
// Inverse of TorsoLeftFromYaw; yaw in (-180, 180].
double YawFromTorsoLeft(const glm::dvec3& torso_dir, const glm::dvec3& torso_left);

// PoseParams (camera frame) -> SkeletonPose (camera frame). The head direction uses the head
// angle with the torso's tilt.
SkeletonPose ToSkeleton(const PoseParams& params);
// SkeletonPose (camera frame) -> PoseParams. The head's own tilt is dropped (1 DOF head).
PoseParams ToParams(const SkeletonPose& pose);

// 3D positions of the 15 joints by forward kinematics (Sec. 3: "we use forward kinematics to
// generate the human posture"): pelvis -> neck along the torso, shoulders at the neck level and
// hips at the pelvis, offset along torso_left by the body's shoulder/hip offsets.
std::array<glm::dvec3, kNumJoints> ForwardKinematics(const SkeletonPose& pose,
                                                     const BodyDimensions& body);
std::array<glm::dvec3, kNumJoints> ForwardKinematics(const PoseParams& params,
                                                     const BodyDimensions& body);

}  // namespace silmocap
