// Anatomical joint limits of the 10-cylinder body, in the body's own frame: the one table the
// sequence solver's depth-sign inference, the refinement's hinge penalties and the metrics'
// violation rate all use.
//
// Source: the normal ranges of motion of the American Academy of Orthopaedic Surgeons (Joint
// Motion: Method of Measuring and Recording, AAOS 1965; as tabulated in Greene and Heckman, The
// Clinical Measurement of Joint Motion, AAOS 1994): hip flexion 120, extension 30, abduction 45,
// adduction 30 degrees; knee flexion 135; shoulder flexion 180, extension 60; elbow flexion 150.
// The model has no pelvis, spine or shoulder girdle of its own and no humeral or femoral
// rotation, so where the body would use those (the spine's flexion, a rotation range: hip 45,
// shoulder 70/90) the ranges below are widened instead, each widening said in joint_limits.cc.
// Every frame of the CMU clips in data/mocap lies inside them (tests/joint_limits_truth_test.cc).
//
// Body frame (core/pose.h): up u = the torso direction (pelvis -> neck), left l = torso_left,
// forward f = l x u (the performer's front; camera_rig.h's forward = cross(torso_left, up)).
// Angles of a limb direction d (unit):
//   sagittal = atan2(d.f, -d.u)   0 = straight down, + = forward (flexion for hips and shoulders)
//   frontal  = asin(d.l_out)      + = away from the body's midline (abduction); l_out = +l for
//                                 the left limbs, -l for the right ones
//   hinge    = the signed angle from the upper to the lower segment about the joint's flexion
//              axis: knees bend backward, elbows forward (flexion > 0); the axis may turn about
//              the upper segment by up to hinge_twist_deg (the rotation the model leaves out).
#pragma once

#include <array>
#include <string_view>

#include "core/body_model.h"
#include "core/pose.h"

namespace silmocap {

// The checked joints.
enum class LimbJoint : int {
  kLeftShoulder = 0,
  kRightShoulder,
  kLeftElbow,
  kRightElbow,
  kLeftHip,
  kRightHip,
  kLeftKnee,
  kRightKnee,
};
inline constexpr int kNumLimbJoints = 8;
std::string_view LimbJointName(LimbJoint j);  // "left_shoulder", ...

struct JointRange {
  double sagittal_min_deg = -180.0, sagittal_max_deg = 180.0;
  double frontal_min_deg = -90.0, frontal_max_deg = 90.0;
  double hinge_min_deg = -180.0, hinge_max_deg = 180.0;
  double hinge_twist_deg = 180.0;  // largest turn of the flexion axis about the upper segment
};

// The AAOS table above, per joint (left and right alike).
const JointRange& JointRangeOf(LimbJoint j);

// The angles of one joint in one pose (degrees), and by how much each lies outside its range
// (0 when inside).
struct JointAngles {
  double sagittal_deg = 0.0;  // shoulders and hips (0 for elbows and knees)
  double frontal_deg = 0.0;   // shoulders and hips
  double hinge_deg = 0.0;     // elbows and knees: flexion (0 = straight)
  double twist_deg = 0.0;     // elbows and knees: turn of the bending plane from the hinge axis
  double excess_deg = 0.0;    // the largest excess over any of the joint's ranges, >= 0
};

// Angles and excess of joint `j` of `pose` (any frame: only directions are used). A nearly
// straight elbow or knee has no bending plane: its twist counts only as far as the bend is
// visible (scaled by the sine of the flexion, so a straight limb never violates the twist).
JointAngles MeasureJoint(const SkeletonPose& pose, LimbJoint j);

// The largest excess over the limits of any joint of `pose` (degrees, 0 = every joint inside).
double MaxJointLimitExcessDeg(const SkeletonPose& pose);

// Soft penalty of a joint-limit excess: 0 inside, ((excess) / margin_deg)^2 outside; what the
// solver's costs use so that a nearly valid pose is not ruled out by measurement noise.
double JointLimitPenalty(double excess_deg, double margin_deg);

}  // namespace silmocap
