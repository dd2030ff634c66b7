#include "solver/sequence/part_sides.h"

#include <gtest/gtest.h>

namespace silmocap {
namespace {

constexpr int kMap = 64;  // cells a side, over a 128-pixel crop at the image's origin

// A pose in a 128 x 128 image: the tracked "left" limbs hang on image left (x = 40), the
// "right" ones on image right (x = 88); height 100 px.
Pose2d TwoColumnPose() {
  Pose2d p;
  p.height_px = 100.0;
  auto set = [&](Joint j, double x, double y) { p.joints_px[Index(j)] = {x, y}; };
  set(Joint::kLeftShoulder, 40, 30);
  set(Joint::kLeftElbow, 40, 45);
  set(Joint::kLeftWrist, 40, 60);
  set(Joint::kRightShoulder, 88, 30);
  set(Joint::kRightElbow, 88, 45);
  set(Joint::kRightWrist, 88, 60);
  set(Joint::kLeftHip, 40, 70);
  set(Joint::kLeftKnee, 40, 90);
  set(Joint::kLeftAnkle, 40, 110);
  set(Joint::kRightHip, 88, 70);
  set(Joint::kRightKnee, 88, 90);
  set(Joint::kRightAnkle, 88, 110);
  return p;
}

// Evidence whose map is background everywhere (Paint then sets columns to one label).
PartEvidence Blank() {
  PartEvidence e;
  e.crop.side_px = 128;
  e.crop.size_px = 128;
  e.map_size = kMap;
  e.part_probabilities.assign(static_cast<size_t>(kNumPartLabels) * kMap * kMap, 0.0f);
  e.joint_heatmaps.assign(static_cast<size_t>(kNumJoints) * kMap * kMap, 0.0f);
  for (int i = 0; i < kMap * kMap; ++i) e.part_probabilities[i] = 1.0f;
  return e;
}

// Columns [x0, x1) of the image (px) show `label` with probability 1.
void Paint(int label, double x0, double x1, PartEvidence* e) {
  for (int row = 0; row < kMap; ++row) {
    for (int col = 0; col < kMap; ++col) {
      const double x = (col + 0.5) * 2.0;
      if (x < x0 || x >= x1) continue;
      for (int l = 0; l < kNumPartLabels; ++l) {
        e->part_probabilities[(static_cast<size_t>(l) * kMap + row) * kMap + col] =
            l == label ? 1.0f : 0.0f;
      }
    }
  }
}

int Label(Segment s) { return Index(s) + 1; }

// The network's upper arms painted in the two columns: its left one on the tracked "left"
// column when `a_is_left`, else its right one.
PartEvidence Columns(bool a_is_left) {
  PartEvidence e = Blank();
  const double a0 = 30, a1 = 50, b0 = 78, b1 = 98;
  const bool l = a_is_left;
  // Full-height columns: the legs below the arms read the arm labels too, which are not theirs.
  Paint(Label(l ? Segment::kLeftUpperArm : Segment::kRightUpperArm), a0, a1, &e);
  Paint(Label(l ? Segment::kRightUpperArm : Segment::kLeftUpperArm), b0, b1, &e);
  return e;
}

TEST(MeasurePartSides, TheNetworksSidesAlongTheTrackedArmsSayWhichIsLeft) {
  const BodyDimensions body = Table1Body();
  const Pose2d pose = TwoColumnPose();
  const PartSideEvidence same = MeasurePartSides(Columns(true), pose, body);
  const PartSideEvidence swapped = MeasurePartSides(Columns(false), pose, body);
  // Every sample along both tracked arms holds an arm class (the upper arm's and the forearm's
  // column are the same): the vote is full.
  EXPECT_GT(same.arms_a_left, 0.9);
  EXPECT_LT(swapped.arms_a_left, -0.9);
  // The legs' columns show arm classes only: no word on the legs.
  EXPECT_EQ(same.legs_a_left, 0.0);
  EXPECT_EQ(swapped.legs_a_left, 0.0);
}

TEST(MeasurePartSides, LimbsOnTheSamePixelsCancel) {
  const BodyDimensions body = Table1Body();
  Pose2d pose = TwoColumnPose();
  // Both tracked arms down the same column: whatever the map says there votes for both.
  for (Joint j : {Joint::kRightShoulder, Joint::kRightElbow, Joint::kRightWrist}) {
    pose.joints_px[Index(j)].x = 40;
  }
  EXPECT_NEAR(MeasurePartSides(Columns(true), pose, body).arms_a_left, 0.0, 1e-9);
}

TEST(MeasurePartSides, NoLimbClassesNoVote) {
  const BodyDimensions body = Table1Body();
  const PartSideEvidence e = MeasurePartSides(Blank(), TwoColumnPose(), body);
  EXPECT_EQ(e.arms_a_left, 0.0);
  EXPECT_EQ(e.legs_a_left, 0.0);
  EXPECT_EQ(e.facing, 0.0);
}

TEST(MeasurePartSides, FacingFollowsTheNetworksOwnRootsAndTheirConfidence) {
  const BodyDimensions body = Table1Body();
  const Pose2d pose = TwoColumnPose();
  const double s = pose.height_px / body.Height();
  PartEvidence e = Blank();
  // The network's left shoulder and hip a full root offset to image right of the axis, its
  // right ones as far to image left: a performer facing the camera (cos yaw = 1).
  auto place = [&](Joint left, double offset_m, double conf) {
    e.peaks[Index(left)] = {{64 + offset_m * s, 40}, conf};
    e.peaks[Index(MirrorJoint(left))] = {{64 - offset_m * s, 40}, conf};
  };
  place(Joint::kLeftShoulder, body.shoulder_offset_m, 1.0);
  place(Joint::kLeftHip, body.hip_offset_m, 1.0);
  EXPECT_NEAR(MeasurePartSides(e, pose, body).facing, 1.0, 1e-9);
  // Mirrored: the back view.
  place(Joint::kLeftShoulder, -body.shoulder_offset_m, 1.0);
  place(Joint::kLeftHip, -body.hip_offset_m, 1.0);
  EXPECT_NEAR(MeasurePartSides(e, pose, body).facing, -1.0, 1e-9);
  // Half as confident: half the word. Below the confidence floor: none.
  place(Joint::kLeftShoulder, -body.shoulder_offset_m, 0.5);
  place(Joint::kLeftHip, -body.hip_offset_m, 0.5);
  EXPECT_NEAR(MeasurePartSides(e, pose, body).facing, -0.5, 1e-9);
  place(Joint::kLeftShoulder, -body.shoulder_offset_m, 0.1);
  place(Joint::kLeftHip, -body.hip_offset_m, 0.1);
  EXPECT_EQ(MeasurePartSides(e, pose, body).facing, 0.0);
}

}  // namespace
}  // namespace silmocap
