#include "core/pose.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace silmocap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Index of a limb segment's angle_deg in PoseParams::v (tilt is the next entry). Limb segments
// follow head and torso in Segment order, so limb k (0..7) is Segment k + 2.
size_t LimbIndex(Segment s) {
  SILMOCAP_CHECK(s != Segment::kHead && s != Segment::kTorso);
  return 7 + 2 * static_cast<size_t>(Index(s) - 2);
}

// Rodrigues rotation of v about unit axis k by angle (rad).
glm::dvec3 Rotate(const glm::dvec3& v, const glm::dvec3& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c);
}

// Smallest rotation taking unit `from` to unit `to`, applied to v.
glm::dvec3 RotateFromTo(const glm::dvec3& v, const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 axis = glm::cross(from, to);
  const double s = glm::length(axis);
  const double c = glm::dot(from, to);
  if (s < 1e-12) {
    if (c > 0) return v;
    // Opposite vectors: rotate by pi about any axis perpendicular to `from` (z here, since the
    // callers use from = +/-y).
    return Rotate(v, glm::dvec3(0, 0, 1), kPi);
  }
  return Rotate(v, axis / s, std::atan2(s, c));
}

}  // namespace

double PoseParams::angle_deg(Segment s) const {
  if (s == Segment::kHead) return v[3];
  if (s == Segment::kTorso) return v[4];
  return v[LimbIndex(s)];
}

double PoseParams::tilt_deg(Segment s) const {
  if (s == Segment::kHead || s == Segment::kTorso) return v[5];
  return v[LimbIndex(s) + 1];
}

void PoseParams::set_angle_deg(Segment s, double angle_deg) {
  if (s == Segment::kHead) {
    v[3] = angle_deg;
  } else if (s == Segment::kTorso) {
    v[4] = angle_deg;
  } else {
    v[LimbIndex(s)] = angle_deg;
  }
}

void PoseParams::set_tilt_deg(Segment s, double tilt_deg) {
  SILMOCAP_CHECK(s != Segment::kHead);
  if (s == Segment::kTorso) {
    v[5] = tilt_deg;
  } else {
    v[LimbIndex(s) + 1] = tilt_deg;
  }
}

std::array<const char*, PoseParams::kSize> PoseParams::Names() {
  return {"pelvis_x",
          "pelvis_y",
          "pelvis_z",
          "head.angle_deg",
          "torso.angle_deg",
          "torso.tilt_deg",
          "torso.yaw_deg",
          "left_upper_arm.angle_deg",
          "left_upper_arm.tilt_deg",
          "left_lower_arm.angle_deg",
          "left_lower_arm.tilt_deg",
          "right_upper_arm.angle_deg",
          "right_upper_arm.tilt_deg",
          "right_lower_arm.angle_deg",
          "right_lower_arm.tilt_deg",
          "left_upper_leg.angle_deg",
          "left_upper_leg.tilt_deg",
          "left_lower_leg.angle_deg",
          "left_lower_leg.tilt_deg",
          "right_upper_leg.angle_deg",
          "right_upper_leg.tilt_deg",
          "right_lower_leg.angle_deg",
          "right_lower_leg.tilt_deg"};
}

glm::dvec3 DirectionFromAngles(double angle_deg, double tilt_deg) {
  const double a = angle_deg * kDeg, t = tilt_deg * kDeg;
  return {std::cos(t) * std::cos(a), std::cos(t) * std::sin(a), std::sin(t)};
}

void AnglesFromDirection(const glm::dvec3& d, double* angle_deg, double* tilt_deg) {
  const double planar = std::hypot(d.x, d.y);
  double a = std::atan2(d.y, d.x) / kDeg;
  if (a < 0.0) a += 360.0;
  if (a >= 360.0) a -= 360.0;
  *angle_deg = a;
  *tilt_deg = std::atan2(d.z, planar) / kDeg;
}

glm::dvec3 TorsoLeftFromYaw(const glm::dvec3& torso_dir, double yaw_deg) {
  const double y = yaw_deg * kDeg;
  const glm::dvec3 left0(std::cos(y), 0.0, -std::sin(y));
  return RotateFromTo(left0, glm::dvec3(0, 1, 0), glm::normalize(torso_dir));
}

double YawFromTorsoLeft(const glm::dvec3& torso_dir, const glm::dvec3& torso_left) {
  const glm::dvec3 left0 = RotateFromTo(torso_left, glm::normalize(torso_dir), glm::dvec3(0, 1, 0));
  return std::atan2(-left0.z, left0.x) / kDeg;
}

SkeletonPose ToSkeleton(const PoseParams& p) {
  SkeletonPose pose;
  pose.pelvis = p.pelvis();
  for (int i = 0; i < kNumSegments; ++i) {
    const Segment s = SegmentAt(i);
    pose.direction[i] = DirectionFromAngles(p.angle_deg(s), p.tilt_deg(s));
  }
  pose.torso_left = TorsoLeftFromYaw(pose.direction[Index(Segment::kTorso)], p.torso_yaw_deg());
  return pose;
}

PoseParams ToParams(const SkeletonPose& pose) {
  PoseParams p;
  p.set_pelvis(pose.pelvis);
  double a = 0.0, t = 0.0;
  AnglesFromDirection(pose.direction[Index(Segment::kTorso)], &a, &t);
  p.torso_angle_deg() = a;
  p.torso_tilt_deg() = t;
  p.torso_yaw_deg() = YawFromTorsoLeft(pose.direction[Index(Segment::kTorso)], pose.torso_left);
  AnglesFromDirection(pose.direction[Index(Segment::kHead)], &a, &t);
  p.head_angle_deg() = a;
  for (Segment s : kLimbSegments) {
    AnglesFromDirection(pose.direction[Index(s)], &a, &t);
    p.set_angle_deg(s, a);
    p.set_tilt_deg(s, t);
  }
  return p;
}

std::array<glm::dvec3, kNumJoints> ForwardKinematics(const SkeletonPose& pose,
                                                     const BodyDimensions& body) {
  std::array<glm::dvec3, kNumJoints> j{};
  auto dir = [&](Segment s) { return glm::normalize(pose.direction[Index(s)]); };
  const glm::dvec3 left = glm::normalize(pose.torso_left);
  j[Index(Joint::kPelvis)] = pose.pelvis;
  j[Index(Joint::kNeck)] = pose.pelvis + body.length(Segment::kTorso) * dir(Segment::kTorso);
  j[Index(Joint::kHeadTop)] =
      j[Index(Joint::kNeck)] + body.length(Segment::kHead) * dir(Segment::kHead);
  j[Index(Joint::kLeftShoulder)] = j[Index(Joint::kNeck)] + body.shoulder_offset_m * left;
  j[Index(Joint::kRightShoulder)] = j[Index(Joint::kNeck)] - body.shoulder_offset_m * left;
  j[Index(Joint::kLeftHip)] = pose.pelvis + body.hip_offset_m * left;
  j[Index(Joint::kRightHip)] = pose.pelvis - body.hip_offset_m * left;
  // Limbs: each distal joint is its proximal joint plus length * direction, in Segment order
  // (upper before lower, so the proximal joint is always known).
  for (Segment s : kLimbSegments) {
    j[Index(DistalJoint(s))] = j[Index(ProximalJoint(s))] + body.length(s) * dir(s);
  }
  return j;
}

std::array<glm::dvec3, kNumJoints> ForwardKinematics(const PoseParams& params,
                                                     const BodyDimensions& body) {
  return ForwardKinematics(ToSkeleton(params), body);
}

}  // namespace silmocap
