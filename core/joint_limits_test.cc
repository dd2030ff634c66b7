#include "core/joint_limits.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace silmocap {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// Standing, facing the camera (yaw 0: forward = +z, the performer's left = +x), every limb
// hanging.
SkeletonPose Standing() {
  SkeletonPose p;
  p.torso_left = {1.0, 0.0, 0.0};
  p.direction[Index(Segment::kTorso)] = {0.0, 1.0, 0.0};
  p.direction[Index(Segment::kHead)] = {0.0, 1.0, 0.0};
  for (Segment s : kLimbSegments) p.direction[Index(s)] = {0.0, -1.0, 0.0};
  return p;
}

// Sagittal direction at angle a (0 = down, + = forward).
glm::dvec3 Sagittal(double a_deg) {
  return {0.0, -std::cos(a_deg * kDegToRad), std::sin(a_deg * kDegToRad)};
}

TEST(JointLimits, TheTableIsTheAaosRangesWidenedWhereTheModelLacksJoints) {
  const JointRange& knee = JointRangeOf(LimbJoint::kLeftKnee);
  EXPECT_DOUBLE_EQ(knee.hinge_max_deg, 140.0);  // flexion 135, straight shank
  EXPECT_DOUBLE_EQ(knee.hinge_min_deg, -5.0);   // hyperextension
  const JointRange& hip = JointRangeOf(LimbJoint::kRightHip);
  EXPECT_DOUBLE_EQ(hip.sagittal_min_deg, -30.0);  // extension 30
  EXPECT_DOUBLE_EQ(hip.sagittal_max_deg, 150.0);  // flexion 120 + the spine's 30
  EXPECT_DOUBLE_EQ(JointRangeOf(LimbJoint::kLeftShoulder).sagittal_min_deg, -60.0);
  EXPECT_DOUBLE_EQ(JointRangeOf(LimbJoint::kRightElbow).hinge_max_deg, 165.0);
  for (int j = 0; j < kNumLimbJoints; ++j) {
    EXPECT_FALSE(LimbJointName(static_cast<LimbJoint>(j)).empty());
  }
}

TEST(JointLimits, StandingIsInsideEveryRange) {
  EXPECT_NEAR(MaxJointLimitExcessDeg(Standing()), 0.0, 1e-9);
}

TEST(JointLimits, KneesBendBackwardOnly) {
  SkeletonPose p = Standing();
  p.direction[Index(Segment::kLeftLowerLeg)] = Sagittal(-60.0);  // heel toward the buttock
  JointAngles a = MeasureJoint(p, LimbJoint::kLeftKnee);
  EXPECT_NEAR(a.hinge_deg, 60.0, 1e-6);
  EXPECT_NEAR(a.excess_deg, 0.0, 1e-9);
  p.direction[Index(Segment::kLeftLowerLeg)] = Sagittal(30.0);  // the shank forward: 30 too far
  a = MeasureJoint(p, LimbJoint::kLeftKnee);
  EXPECT_NEAR(a.hinge_deg, -30.0, 1e-6);
  EXPECT_NEAR(a.excess_deg, 25.0, 1e-6);
  EXPECT_NEAR(MaxJointLimitExcessDeg(p), 25.0, 1e-6);
}

TEST(JointLimits, HipExtensionAndShoulderExtensionAreBounded) {
  SkeletonPose p = Standing();
  p.direction[Index(Segment::kRightUpperLeg)] = Sagittal(-50.0);  // extension 50 > 30
  p.direction[Index(Segment::kRightLowerLeg)] = Sagittal(-50.0);
  EXPECT_NEAR(MeasureJoint(p, LimbJoint::kRightHip).excess_deg, 20.0, 1e-6);
  p = Standing();
  p.direction[Index(Segment::kLeftUpperArm)] = Sagittal(-80.0);  // extension 80 > 60
  p.direction[Index(Segment::kLeftLowerArm)] = Sagittal(-80.0);
  EXPECT_NEAR(MeasureJoint(p, LimbJoint::kLeftShoulder).excess_deg, 20.0, 1e-6);
  p.direction[Index(Segment::kLeftUpperArm)] = Sagittal(170.0);  // flexion overhead: fine
  p.direction[Index(Segment::kLeftLowerArm)] = Sagittal(170.0);
  EXPECT_NEAR(MeasureJoint(p, LimbJoint::kLeftShoulder).excess_deg, 0.0, 1e-9);
}

TEST(JointLimitPenalty, ZeroInsideQuadraticOutside) {
  EXPECT_DOUBLE_EQ(JointLimitPenalty(0.0, 8.0), 0.0);
  EXPECT_DOUBLE_EQ(JointLimitPenalty(8.0, 8.0), 1.0);
  EXPECT_DOUBLE_EQ(JointLimitPenalty(16.0, 8.0), 4.0);
}

}  // namespace
}  // namespace silmocap
