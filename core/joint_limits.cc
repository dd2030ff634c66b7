#include "core/joint_limits.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace silmocap {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

struct BodyFrame {
  glm::dvec3 up, left, forward;
};

BodyFrame FrameOf(const SkeletonPose& pose) {
  BodyFrame b;
  b.up = glm::normalize(pose.direction[Index(Segment::kTorso)]);
  glm::dvec3 l = pose.torso_left - glm::dot(pose.torso_left, b.up) * b.up;
  b.left = glm::length(l) > 1e-9 ? glm::normalize(l) : glm::dvec3(1.0, 0.0, 0.0);
  b.forward = glm::cross(b.left, b.up);
  return b;
}

double Clamp1(double v) { return std::clamp(v, -1.0, 1.0); }

// Excess of v over [lo, hi] (0 inside).
double Excess(double v, double lo, double hi) {
  if (v < lo) return lo - v;
  if (v > hi) return v - hi;
  return 0.0;
}

struct LimbOf {
  Segment upper, lower;
  bool left;
  bool arm;
};

LimbOf Limb(LimbJoint j) {
  switch (j) {
    case LimbJoint::kLeftShoulder:
    case LimbJoint::kLeftElbow:
      return {Segment::kLeftUpperArm, Segment::kLeftLowerArm, true, true};
    case LimbJoint::kRightShoulder:
    case LimbJoint::kRightElbow:
      return {Segment::kRightUpperArm, Segment::kRightLowerArm, false, true};
    case LimbJoint::kLeftHip:
    case LimbJoint::kLeftKnee:
      return {Segment::kLeftUpperLeg, Segment::kLeftLowerLeg, true, false};
    case LimbJoint::kRightHip:
    case LimbJoint::kRightKnee:
      return {Segment::kRightUpperLeg, Segment::kRightLowerLeg, false, false};
  }
  return {Segment::kLeftUpperArm, Segment::kLeftLowerArm, true, true};
}

bool IsHinge(LimbJoint j) {
  return j == LimbJoint::kLeftElbow || j == LimbJoint::kRightElbow || j == LimbJoint::kLeftKnee ||
         j == LimbJoint::kRightKnee;
}

}  // namespace

std::string_view LimbJointName(LimbJoint j) {
  static constexpr std::array<std::string_view, kNumLimbJoints> kNames = {"left_shoulder",
                                                                          "right_shoulder",
                                                                          "left_elbow",
                                                                          "right_elbow",
                                                                          "left_hip",
                                                                          "right_hip",
                                                                          "left_knee",
                                                                          "right_knee"};
  return kNames[static_cast<int>(j)];
}

const JointRange& JointRangeOf(LimbJoint j) {
  // Shoulders: the model's arm swings freely forward, sideways and overhead (flexion and
  // abduction 180); behind the body it reaches extension 60, and across the body (adduction)
  // 60 from the sagittal plane: the table's horizontal adduction of the flexed arm is wider, but
  // the model has no shoulder girdle to bring the arm across the chest.
  static const JointRange kShoulder{-60.0, 180.0, -60.0, 90.0, -180.0, 180.0, 180.0};
  // Hips: flexion 120, extension 30, abduction 45, adduction 30. The model's hip angle is taken
  // from the torso line (pelvis -> neck), so the spine's own flexion (about 30) adds to the
  // hip's flexion and the pelvis's tilt to its abduction (20): the CMU salsa reaches 131 and 49.
  static const JointRange kHip{-30.0, 150.0, -30.0, 65.0, -180.0, 180.0, 180.0};
  // Knees: flexion 135 (140 with the model's straight shank), hyperextension 5; the bending
  // plane turns with the hip's rotation (45 either way, 60 with the model's missing pelvis).
  static const JointRange kKnee{0.0, 0.0, 0.0, 0.0, -5.0, 140.0, 60.0};
  // Elbows: flexion 150 (165 between the model's straight cylinders); the bending plane turns
  // with the humerus, whose rotation (internal 70, external 90, and more with the shoulder
  // girdle) lets the forearm bend toward any side: a hand behind the back bends the elbow
  // "backward" in the body frame (CMU 131_01 does). So only the amount of bending is limited.
  static const JointRange kElbow{0.0, 0.0, 0.0, 0.0, 0.0, 165.0, 180.0};
  switch (j) {
    case LimbJoint::kLeftShoulder:
    case LimbJoint::kRightShoulder:
      return kShoulder;
    case LimbJoint::kLeftHip:
    case LimbJoint::kRightHip:
      return kHip;
    case LimbJoint::kLeftKnee:
    case LimbJoint::kRightKnee:
      return kKnee;
    default:
      return kElbow;
  }
}

JointAngles MeasureJoint(const SkeletonPose& pose, LimbJoint j) {
  const BodyFrame b = FrameOf(pose);
  const LimbOf limb = Limb(j);
  const JointRange& r = JointRangeOf(j);
  JointAngles a;
  const glm::dvec3 t = glm::normalize(pose.direction[Index(limb.upper)]);
  if (!IsHinge(j)) {
    const glm::dvec3 out = limb.left ? b.left : -b.left;
    a.frontal_deg = std::asin(Clamp1(glm::dot(t, out))) * kRadToDeg;
    if (limb.arm) {
      // Shoulders: how far behind the frontal plane the arm points (extension); the arm swings
      // through the vertical overhead, where a sagittal angle would wrap.
      a.sagittal_deg = -std::asin(Clamp1(std::max(0.0, -glm::dot(t, b.forward)))) * kRadToDeg;
      a.excess_deg = std::max(Excess(a.sagittal_deg, r.sagittal_min_deg, r.sagittal_max_deg),
                              Excess(a.frontal_deg, r.frontal_min_deg, r.frontal_max_deg));
    } else {
      a.sagittal_deg = std::atan2(glm::dot(t, b.forward), -glm::dot(t, b.up)) * kRadToDeg;
      a.excess_deg = std::max(Excess(a.sagittal_deg, r.sagittal_min_deg, r.sagittal_max_deg),
                              Excess(a.frontal_deg, r.frontal_min_deg, r.frontal_max_deg));
    }
    return a;
  }
  // Hinges: the flexion axis is the body's left axis made perpendicular to the upper segment;
  // knees bend toward axis x upper (backward for a hanging thigh, down for a raised one),
  // elbows the other way (forward).
  const glm::dvec3 s = glm::normalize(pose.direction[Index(limb.lower)]);
  const double bend = std::acos(Clamp1(glm::dot(t, s))) * kRadToDeg;
  if (r.hinge_twist_deg >= 180.0) {
    // Any bending plane: only the amount of bending counts.
    a.hinge_deg = bend;
    a.excess_deg = Excess(bend, r.hinge_min_deg, r.hinge_max_deg);
    return a;
  }
  glm::dvec3 axis = b.left - glm::dot(b.left, t) * t;
  if (glm::length(axis) < 1e-6) axis = b.forward - glm::dot(b.forward, t) * t;
  axis = glm::normalize(axis);
  glm::dvec3 toward = glm::cross(axis, t);
  if (limb.arm) toward = -toward;
  const glm::dvec3 s_perp = s - glm::dot(s, t) * t;
  double twist = 0.0;
  if (glm::length(s_perp) > 1e-9) {
    twist = std::acos(Clamp1(glm::dot(glm::normalize(s_perp), toward))) * kRadToDeg;
  }
  // A bend more than 90 degrees off the flexion direction is a bend the wrong way.
  a.hinge_deg = twist <= 90.0 ? bend : -bend;
  a.twist_deg = twist <= 90.0 ? twist : 180.0 - twist;
  const double visible = std::sin(bend / kRadToDeg);
  const double twist_excess =
      twist <= 90.0 ? std::max(0.0, twist - r.hinge_twist_deg) * visible : 0.0;
  a.excess_deg = std::max(Excess(a.hinge_deg, r.hinge_min_deg, r.hinge_max_deg), twist_excess);
  return a;
}

double MaxJointLimitExcessDeg(const SkeletonPose& pose) {
  double worst = 0.0;
  for (int j = 0; j < kNumLimbJoints; ++j) {
    worst = std::max(worst, MeasureJoint(pose, static_cast<LimbJoint>(j)).excess_deg);
  }
  return worst;
}

double JointLimitPenalty(double excess_deg, double margin_deg) {
  if (excess_deg <= 0.0) return 0.0;
  const double x = excess_deg / margin_deg;
  return x * x;
}

}  // namespace silmocap
