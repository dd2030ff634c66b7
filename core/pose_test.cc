#include "core/pose.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace silmocap {
namespace {

void ExpectVecNear(const glm::dvec3& a, const glm::dvec3& b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

double AngleDiffDeg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  return std::abs(d);
}

// Upright, facing the camera, all in the image plane: torso/head at 90 degrees (up).
PoseParams Upright() {
  PoseParams p;
  p.set_pelvis({0.1, 0.9, -3.0});
  p.head_angle_deg() = 90.0;
  p.torso_angle_deg() = 90.0;
  p.torso_tilt_deg() = 0.0;
  p.torso_yaw_deg() = 0.0;
  for (Segment s : kLimbSegments) p.set_angle_deg(s, 270.0);  // hanging down
  return p;
}

TEST(ForwardKinematics, TPoseMatchesHandComputedJoints) {
  const BodyDimensions body = Table1Body(1.75);
  PoseParams p = Upright();
  // Arms straight out. Facing the camera (yaw 0) the performer's left is +x (torso_left), so the
  // left arm points at 0 degrees (image right) and the right arm at 180 degrees.
  p.set_angle_deg(Segment::kLeftUpperArm, 0.0);
  p.set_angle_deg(Segment::kLeftLowerArm, 0.0);
  p.set_angle_deg(Segment::kRightUpperArm, 180.0);
  p.set_angle_deg(Segment::kRightLowerArm, 180.0);
  const auto j = ForwardKinematics(p, body);
  const glm::dvec3 pelvis(0.1, 0.9, -3.0);
  // Table 1 at 1.75 m: lengths in cm = table units; shoulder offset = (40 - 10) / 2 cm,
  // hip offset = (40 - 20) / 2 cm.
  ExpectVecNear(j[Index(Joint::kPelvis)], pelvis, 1e-12, "pelvis");
  ExpectVecNear(j[Index(Joint::kNeck)], pelvis + glm::dvec3(0, 0.52, 0), 1e-12, "neck");
  ExpectVecNear(j[Index(Joint::kHeadTop)], pelvis + glm::dvec3(0, 0.77, 0), 1e-12, "head_top");
  ExpectVecNear(
      j[Index(Joint::kLeftShoulder)], pelvis + glm::dvec3(0.15, 0.52, 0), 1e-12, "l shoulder");
  ExpectVecNear(
      j[Index(Joint::kRightShoulder)], pelvis + glm::dvec3(-0.15, 0.52, 0), 1e-12, "r shoulder");
  ExpectVecNear(j[Index(Joint::kLeftElbow)], pelvis + glm::dvec3(0.40, 0.52, 0), 1e-12, "l elbow");
  ExpectVecNear(j[Index(Joint::kLeftWrist)], pelvis + glm::dvec3(0.75, 0.52, 0), 1e-12, "l wrist");
  ExpectVecNear(
      j[Index(Joint::kRightWrist)], pelvis + glm::dvec3(-0.75, 0.52, 0), 1e-12, "r wrist");
  ExpectVecNear(j[Index(Joint::kLeftHip)], pelvis + glm::dvec3(0.10, 0, 0), 1e-12, "l hip");
  ExpectVecNear(j[Index(Joint::kLeftKnee)], pelvis + glm::dvec3(0.10, -0.46, 0), 1e-12, "l knee");
  ExpectVecNear(j[Index(Joint::kLeftAnkle)], pelvis + glm::dvec3(0.10, -0.98, 0), 1e-12, "l ankle");
  ExpectVecNear(
      j[Index(Joint::kRightAnkle)], pelvis + glm::dvec3(-0.10, -0.98, 0), 1e-12, "r ankle");
  // Standing height = head top to ankle.
  EXPECT_NEAR(j[Index(Joint::kHeadTop)].y - j[Index(Joint::kLeftAnkle)].y, body.Height(), 1e-12);
}

TEST(ForwardKinematics, ArmAt45DegreesTiltedTowardCamera) {
  const BodyDimensions body = Table1Body(1.75);
  PoseParams p = Upright();
  p.set_pelvis({0, 0, 0});
  // Left upper arm: image angle 45 (up and right), tilted 30 degrees toward the camera.
  p.set_angle_deg(Segment::kLeftUpperArm, 45.0);
  p.set_tilt_deg(Segment::kLeftUpperArm, 30.0);
  const auto j = ForwardKinematics(p, body);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), h = std::sqrt(0.5);
  const glm::dvec3 shoulder(0.15, 0.52, 0.0);
  ExpectVecNear(
      j[Index(Joint::kLeftElbow)], shoulder + 0.25 * glm::dvec3(c * h, c * h, s), 1e-12, "elbow");
  // The lower arm still hangs down from the elbow.
  ExpectVecNear(j[Index(Joint::kLeftWrist)],
                j[Index(Joint::kLeftElbow)] + glm::dvec3(0, -0.35, 0),
                1e-12,
                "wrist");
  // Distal end nearer the camera (z toward the camera) for positive tilt.
  EXPECT_GT(j[Index(Joint::kLeftElbow)].z, j[Index(Joint::kLeftShoulder)].z);
}

TEST(ForwardKinematics, Yaw90PutsShouldersOnTheDepthAxis) {
  const BodyDimensions body = Table1Body(1.75);
  PoseParams p = Upright();
  p.set_pelvis({0, 0, 0});
  p.torso_yaw_deg() = 90.0;  // facing image right: the performer's left is away from the camera
  const auto j = ForwardKinematics(p, body);
  ExpectVecNear(j[Index(Joint::kLeftShoulder)], glm::dvec3(0, 0.52, -0.15), 1e-12, "l shoulder");
  ExpectVecNear(j[Index(Joint::kRightShoulder)], glm::dvec3(0, 0.52, 0.15), 1e-12, "r shoulder");
  ExpectVecNear(j[Index(Joint::kLeftHip)], glm::dvec3(0, 0, -0.10), 1e-12, "l hip");
  ExpectVecNear(j[Index(Joint::kRightHip)], glm::dvec3(0, 0, 0.10), 1e-12, "r hip");
  // Yaw -90: the other way round.
  p.torso_yaw_deg() = -90.0;
  const auto k = ForwardKinematics(p, body);
  EXPECT_NEAR(k[Index(Joint::kLeftShoulder)].z, 0.15, 1e-12);
}

TEST(ForwardKinematics, BentForwardTorsoCarriesShouldersAndHead) {
  const BodyDimensions body = Table1Body(1.75);
  PoseParams p = Upright();
  p.set_pelvis({0, 0, 0});
  p.torso_tilt_deg() = 90.0;  // torso pointing straight at the camera
  p.head_angle_deg() = 90.0;  // the head shares the torso's tilt, so it points at the camera too
  const auto j = ForwardKinematics(p, body);
  ExpectVecNear(j[Index(Joint::kNeck)], glm::dvec3(0, 0, 0.52), 1e-9, "neck");
  ExpectVecNear(j[Index(Joint::kHeadTop)], glm::dvec3(0, 0, 0.77), 1e-9, "head_top");
  // torso_left stays +x (smallest rotation of +y onto +z is about x).
  ExpectVecNear(j[Index(Joint::kLeftShoulder)], glm::dvec3(0.15, 0, 0.52), 1e-9, "l shoulder");
}

TEST(DirectionFromAngles, AnglesRoundTripAndConventions) {
  ExpectVecNear(DirectionFromAngles(0, 0), {1, 0, 0}, 1e-15, "right");
  ExpectVecNear(DirectionFromAngles(90, 0), {0, 1, 0}, 1e-15, "up");
  ExpectVecNear(DirectionFromAngles(123, 90), {0, 0, 1}, 1e-15, "toward camera");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> a(0, 360), t(-89.9, 89.9), scale(0.1, 10.0);
  for (int i = 0; i < 200; ++i) {
    const double angle = a(rng), tilt = t(rng);
    double angle2 = 0, tilt2 = 0;
    AnglesFromDirection(scale(rng) * DirectionFromAngles(angle, tilt), &angle2, &tilt2);
    EXPECT_LT(AngleDiffDeg(angle, angle2), 1e-9);
    EXPECT_NEAR(tilt, tilt2, 1e-9);
    EXPECT_GE(angle2, 0.0);
    EXPECT_LT(angle2, 360.0);
  }
}

TEST(PoseParams, ToSkeletonToParamsRoundTripsRandomPoses) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> a(0, 360), t(-85, 85), yaw(-179.9, 179.9), x(-3, 3);
  const BodyDimensions body = Table1Body();
  for (int i = 0; i < 300; ++i) {
    PoseParams p;
    p.set_pelvis({x(rng), x(rng), x(rng)});
    p.head_angle_deg() = a(rng);
    p.torso_angle_deg() = a(rng);
    p.torso_tilt_deg() = t(rng);
    p.torso_yaw_deg() = yaw(rng);
    for (Segment s : kLimbSegments) {
      p.set_angle_deg(s, a(rng));
      p.set_tilt_deg(s, t(rng));
    }
    const SkeletonPose sk = ToSkeleton(p);
    // Unit directions, torso_left perpendicular to the torso.
    for (const glm::dvec3& d : sk.direction) EXPECT_NEAR(glm::length(d), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(sk.torso_left, sk.direction[Index(Segment::kTorso)]), 0.0, 1e-12);
    const PoseParams back = ToParams(sk);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back.v[k], p.v[k], 1e-12);
    for (int k = 3; k < PoseParams::kSize; ++k) {
      EXPECT_LT(AngleDiffDeg(back.v[k], p.v[k]), 1e-8) << PoseParams::Names()[k];
    }
    // And the other way: SkeletonPose -> params -> SkeletonPose (the head's tilt is the torso's
    // here, so nothing is dropped) gives the same joints.
    const auto j1 = ForwardKinematics(sk, body);
    const auto j2 = ForwardKinematics(ToSkeleton(back), body);
    for (int j = 0; j < kNumJoints; ++j)
      ExpectVecNear(j1[j], j2[j], 1e-9, std::string(JointName(JointAt(j))));
  }
}

TEST(PoseParams, HeadTiltIsDroppedByToParams) {
  SkeletonPose sk = ToSkeleton(Upright());
  sk.direction[Index(Segment::kHead)] = glm::normalize(glm::dvec3(0, 1, 1));  // nodding toward us
  const PoseParams p = ToParams(sk);
  EXPECT_NEAR(p.head_angle_deg(), 90.0, 1e-12);
  EXPECT_NEAR(p.tilt_deg(Segment::kHead), p.torso_tilt_deg(), 0.0);
}

TEST(TorsoYaw, YawRoundTripsForTiltedTorsos) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> a(0, 360), t(-80, 80), yaw(-179, 179);
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 dir = DirectionFromAngles(a(rng), t(rng));
    const double y = yaw(rng);
    const glm::dvec3 left = TorsoLeftFromYaw(dir, y);
    EXPECT_NEAR(glm::dot(left, dir), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(left), 1.0, 1e-12);
    EXPECT_NEAR(YawFromTorsoLeft(dir, left), y, 1e-9);
  }
  // Upside-down torso (the antiparallel branch) still round-trips.
  EXPECT_NEAR(YawFromTorsoLeft({0, -1, 0}, TorsoLeftFromYaw({0, -1, 0}, 40.0)), 40.0, 1e-9);
}

TEST(PoseParams, NamesAndAccessors) {
  const auto names = PoseParams::Names();
  EXPECT_STREQ(names[0], "pelvis_x");
  EXPECT_STREQ(names[7], "left_upper_arm.angle_deg");
  EXPECT_STREQ(names[22], "right_lower_leg.tilt_deg");
  PoseParams p;
  p.set_angle_deg(Segment::kRightLowerLeg, 12.0);
  p.set_tilt_deg(Segment::kRightLowerLeg, -7.0);
  EXPECT_EQ(p.v[21], 12.0);
  EXPECT_EQ(p.v[22], -7.0);
  p.set_tilt_deg(Segment::kTorso, 5.0);
  EXPECT_EQ(p.tilt_deg(Segment::kHead), 5.0);
}

}  // namespace
}  // namespace silmocap
