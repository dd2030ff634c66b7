#include "solver/sequence/orientation_inference.h"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace silmocap {
namespace {

constexpr double kDepthRatio = 0.5;  // the torso's depth / width (BodyDimensions)
constexpr int kFrames = 30;

// A performer whose torso is seen at full width (a frontal or a back view: the width alone
// cannot tell which), whose feet move down the image at `approach` (standing heights / s): one
// coming nearer a perspective camera.
OrientationCues Frontal(double approach) {
  OrientationCues c;
  c.usable = true;
  c.width_ratio = 1.0;
  c.approach = approach;
  return c;
}

std::vector<OrientationEstimate> Infer(const std::vector<OrientationCues>& cues,
                                       const std::vector<OrientationConstraint>& constraints = {},
                                       const OrientationInferenceOptions& options = {}) {
  return InferOrientation(cues, constraints, kDepthRatio, options);
}

TEST(InferOrientation, AFrontalPerformerComingNearerFacesTheCamera) {
  const std::vector<OrientationEstimate> est =
      Infer(std::vector<OrientationCues>(kFrames, Frontal(0.15)));
  ASSERT_EQ(est.size(), static_cast<size_t>(kFrames));
  for (const OrientationEstimate& e : est) {
    EXPECT_LT(std::abs(e.yaw_deg), 30.0) << e.yaw_deg;
    EXPECT_TRUE(FacesCamera(e.orientation));
  }
}

TEST(InferOrientation, AFrontalPerformerGoingAwayFacesAway) {
  for (const OrientationEstimate& e :
       Infer(std::vector<OrientationCues>(kFrames, Frontal(-0.15)))) {
    EXPECT_GT(std::abs(e.yaw_deg), 150.0) << e.yaw_deg;
    EXPECT_FALSE(FacesCamera(e.orientation));
  }
}

TEST(InferOrientation, FootSpeedBelowTheMinimumSaysNothing) {
  // A dance in place moves the foot line a little: below approach_min_rate the estimate is the
  // one without any motion at all, whichever sign.
  const OrientationInferenceOptions o;
  const std::vector<OrientationEstimate> none =
      Infer(std::vector<OrientationCues>(kFrames, Frontal(0.0)));
  for (double rate : {0.9 * o.approach_min_rate, -0.9 * o.approach_min_rate}) {
    const std::vector<OrientationEstimate> slow =
        Infer(std::vector<OrientationCues>(kFrames, Frontal(rate)));
    for (int t = 0; t < kFrames; ++t) EXPECT_EQ(slow[t].yaw_deg, none[t].yaw_deg) << rate;
  }
  // And a weight of 0 silences it at any rate.
  OrientationInferenceOptions off;
  off.approach_weight = 0.0;
  const std::vector<OrientationEstimate> fast =
      Infer(std::vector<OrientationCues>(kFrames, Frontal(0.3)), {}, off);
  for (int t = 0; t < kFrames; ++t) EXPECT_EQ(fast[t].yaw_deg, none[t].yaw_deg);
}

TEST(InferOrientation, ProfileTravelGivesTheSignOfSinYaw) {
  // In profile the torso is seen depth-wide; walking toward image +x faces yaw +90.
  for (double travel : {0.5, -0.5}) {
    OrientationCues c;
    c.usable = true;
    c.width_ratio = kDepthRatio;
    c.travel = travel;
    for (const OrientationEstimate& e : Infer(std::vector<OrientationCues>(kFrames, c))) {
      EXPECT_NEAR(e.yaw_deg, travel > 0.0 ? 90.0 : -90.0, 20.0) << travel;
    }
  }
}

TEST(InferOrientation, TheUsersOrientationOverridesTheApproach) {
  std::vector<OrientationConstraint> constraints(kFrames);
  for (OrientationConstraint& c : constraints) c.orientation = BodyOrientation::kBackwardLeft;
  for (const OrientationEstimate& e :
       Infer(std::vector<OrientationCues>(kFrames, Frontal(0.15)), constraints)) {
    EXPECT_EQ(e.orientation, BodyOrientation::kBackwardLeft) << e.yaw_deg;
  }
}

TEST(InferOrientation, AStatementIsHeldSoftlyUntilRestated) {
  // The user states "backward" on frame 0 only; the frames after it hold it (as UserInputs reads
  // a statement) against weak evidence, but not against strong evidence of the other class.
  std::vector<OrientationConstraint> constraints(kFrames);
  constraints[0].orientation = BodyOrientation::kBackwardLeft;
  for (int t = 1; t < kFrames; ++t) constraints[t].held = BodyOrientation::kBackwardLeft;
  const std::vector<OrientationCues> weak(kFrames, Frontal(0.05));
  for (const OrientationEstimate& e : Infer(weak, constraints)) {
    EXPECT_FALSE(FacesCamera(e.orientation)) << e.yaw_deg;
  }
  // Without the hold, the weak evidence turns the performer after the stated frame.
  OrientationInferenceOptions no_hold;
  no_hold.stated_hold_cost = 0.0;
  const std::vector<OrientationEstimate> free = Infer(weak, constraints, no_hold);
  EXPECT_FALSE(FacesCamera(free.front().orientation));
  EXPECT_TRUE(FacesCamera(free.back().orientation)) << free.back().yaw_deg;
  // Strong evidence (a fast approach) wins over the hold.
  const std::vector<OrientationEstimate> strong =
      Infer(std::vector<OrientationCues>(kFrames, Frontal(0.3)), constraints);
  EXPECT_TRUE(FacesCamera(strong.back().orientation)) << strong.back().yaw_deg;
}

TEST(InferOrientation, ThePartNetworksFacingTellsTheFrontFromTheBack) {
  // A frontal torso, no motion: the width cannot tell the front from the back. The network's
  // own roots can (its left shoulder on image right: cos yaw > 0), and their mirror the other.
  OrientationCues front = Frontal(0.0);
  front.parts_facing = 0.8;
  for (const OrientationEstimate& e : Infer(std::vector<OrientationCues>(kFrames, front))) {
    EXPECT_LT(std::abs(e.yaw_deg), 30.0) << e.yaw_deg;
  }
  OrientationCues back = Frontal(0.0);
  back.parts_facing = -0.8;
  for (const OrientationEstimate& e : Infer(std::vector<OrientationCues>(kFrames, back))) {
    EXPECT_GT(std::abs(e.yaw_deg), 150.0) << e.yaw_deg;
  }
  // A weight of 0 silences it: the estimate is the one without the cue.
  OrientationInferenceOptions off;
  off.part_facing_weight = 0.0;
  const std::vector<OrientationEstimate> none =
      Infer(std::vector<OrientationCues>(kFrames, Frontal(0.0)));
  const std::vector<OrientationEstimate> silenced =
      Infer(std::vector<OrientationCues>(kFrames, back), {}, off);
  for (int t = 0; t < kFrames; ++t) EXPECT_EQ(silenced[t].yaw_deg, none[t].yaw_deg);
}

TEST(InferOrientation, ThePartNetworksOrientationHeadPicksTheClass) {
  // A frontal torso, no motion; the head says backward-right on every frame: the estimate is
  // in that class. A weight of 0 silences it.
  OrientationCues c = Frontal(0.0);
  std::array<double, kNumOrientations> p{};
  p.fill(0.04);
  p[static_cast<int>(BodyOrientation::kBackwardRight)] = 0.8;
  c.parts_orientation = p;
  for (const OrientationEstimate& e : Infer(std::vector<OrientationCues>(kFrames, c))) {
    EXPECT_EQ(e.orientation, BodyOrientation::kBackwardRight) << e.yaw_deg;
  }
  p.fill(0.04);
  p[static_cast<int>(BodyOrientation::kForwardLeft)] = 0.8;
  c.parts_orientation = p;
  for (const OrientationEstimate& e : Infer(std::vector<OrientationCues>(kFrames, c))) {
    EXPECT_EQ(e.orientation, BodyOrientation::kForwardLeft) << e.yaw_deg;
  }
  OrientationInferenceOptions off;
  off.part_orientation_weight = 0.0;
  const std::vector<OrientationEstimate> none =
      Infer(std::vector<OrientationCues>(kFrames, Frontal(0.0)));
  const std::vector<OrientationEstimate> silenced =
      Infer(std::vector<OrientationCues>(kFrames, c), {}, off);
  for (int t = 0; t < kFrames; ++t) EXPECT_EQ(silenced[t].yaw_deg, none[t].yaw_deg);
}

TEST(InferOrientation, ThePartNetworksSidesPickTheTrackedLeftLimbs) {
  // Facing the camera (approach), the network saying the tracked "left" arm and leg are the
  // performer's right: both pairs are taken swapped; and as the tracker has them when it agrees.
  OrientationCues c = Frontal(0.15);
  c.arms_a_left_parts = -0.6;
  c.legs_a_left_parts = -0.6;
  for (const OrientationEstimate& e : Infer(std::vector<OrientationCues>(kFrames, c))) {
    EXPECT_FALSE(e.arms_a_is_left);
    EXPECT_FALSE(e.legs_a_is_left);
  }
  c.arms_a_left_parts = 0.6;
  c.legs_a_left_parts = 0.6;
  for (const OrientationEstimate& e : Infer(std::vector<OrientationCues>(kFrames, c))) {
    EXPECT_TRUE(e.arms_a_is_left);
    EXPECT_TRUE(e.legs_a_is_left);
  }
}

TEST(OrientationInferenceOptions, ApproachRateMustBeAboveTheMinimumRate) {
  OrientationInferenceOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.approach_rate = o.approach_min_rate;
  const Status s = o.Validate();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("solver.sequence.orientation.approach_rate"), std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("solver.sequence.orientation.approach_min_rate"), std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace silmocap
