#include "eval/simulated_user.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "eval/eval_test_util.h"

namespace silmocap {
namespace {

using eval_test::StandingPose;
using eval_test::TruthOf;

// Truth frames of the standing pose with hand-set orientation classes and segment records, so
// the counting rules can be exercised one at a time.
std::vector<FrameTruth> StandingFrames(int n, const BodyDimensions& body) {
  std::vector<FrameTruth> truth;
  for (int i = 0; i < n; ++i) truth.push_back(TruthOf(i, StandingPose(), body));
  return truth;
}

void SetSegment(FrameTruth* t, Segment s, double foreshortening, NearerEnd nearer) {
  t->segments[Index(s)].foreshortening = foreshortening;
  t->segments[Index(s)].nearer_end = nearer;
}

Pose2d AutomaticFromTruth(const FrameTruth& t) {
  Pose2d p;
  p.image_sided = false;
  p.joints_px = t.joints2d;
  return p;
}

TEST(SimulateUser, OrientationChangingTwiceCostsThreeInputs) {
  const BodyDimensions body = Table1Body();
  auto truth = StandingFrames(5, body);
  const BodyOrientation seq[] = {BodyOrientation::kForwardLeft,
                                 BodyOrientation::kForwardLeft,
                                 BodyOrientation::kLeft,
                                 BodyOrientation::kLeft,
                                 BodyOrientation::kForwardLeft};
  for (int i = 0; i < 5; ++i) truth[i].orientation = seq[i];
  InputCounts c;
  auto inputs = SimulateUserWithoutCorrections(truth, {0, 1, 2, 3, 4}, {}, &c);
  ASSERT_TRUE(inputs.ok()) << inputs.status().message();
  EXPECT_EQ(c.orientation, 3);  // first key frame + two changes
  EXPECT_EQ(c.directions, 0);   // the standing pose is in the image plane
  EXPECT_EQ(c.total, 3);
  EXPECT_EQ(inputs->CountInputs(), 3);
  EXPECT_EQ(inputs->At(3).orientation, BodyOrientation::kLeft);
  EXPECT_EQ(inputs->At(4).orientation, BodyOrientation::kForwardLeft);
}

TEST(SimulateUser, ChangeBetweenKeyFramesThatRevertsIsNotSeen) {
  const BodyDimensions body = Table1Body();
  auto truth = StandingFrames(3, body);
  truth[1].orientation = BodyOrientation::kRight;
  InputCounts c;
  ASSERT_TRUE(SimulateUserWithoutCorrections(truth, {0, 2}, {}, &c).ok());
  EXPECT_EQ(c.orientation, 1);
}

TEST(SimulateUser, DirectionFlipsCostOneInputEach) {
  const BodyDimensions body = Table1Body();
  auto truth = StandingFrames(4, body);
  SetSegment(&truth[0], Segment::kLeftUpperArm, 0.5, NearerEnd::kDistal);    // first need: 1
  SetSegment(&truth[1], Segment::kLeftUpperArm, 0.5, NearerEnd::kDistal);    // unchanged: 0
  SetSegment(&truth[2], Segment::kLeftUpperArm, 0.5, NearerEnd::kProximal);  // flip: 1
  SetSegment(&truth[3], Segment::kLeftUpperArm, 0.6, NearerEnd::kDistal);    // flip back: 1
  InputCounts c;
  auto inputs = SimulateUserWithoutCorrections(truth, {0, 1, 2, 3}, {}, &c);
  ASSERT_TRUE(inputs.ok());
  EXPECT_EQ(c.directions, 3);
  EXPECT_EQ(c.total, 1 + 3);
  const int arm = Index(Segment::kLeftUpperArm);
  EXPECT_EQ(inputs->At(0).direction[arm], DepthDirection::kToward);
  EXPECT_EQ(inputs->At(2).direction[arm], DepthDirection::kAway);
  EXPECT_EQ(inputs->At(3).direction[arm], DepthDirection::kToward);
}

TEST(SimulateUser, UnforeshortenedSegmentsKeepTheDirectionInEffect) {
  const BodyDimensions body = Table1Body();
  auto truth = StandingFrames(3, body);
  SetSegment(&truth[0], Segment::kRightLowerLeg, 0.7, NearerEnd::kProximal);  // 1
  // Frame 1: nearly parallel to the image (0.97 >= 0.95) with the other nearer end: no input.
  SetSegment(&truth[1], Segment::kRightLowerLeg, 0.97, NearerEnd::kDistal);
  SetSegment(&truth[2], Segment::kRightLowerLeg, 0.7, NearerEnd::kProximal);  // still in effect
  // The head never needs a direction, however foreshortened.
  SetSegment(&truth[0], Segment::kHead, 0.3, NearerEnd::kDistal);
  InputCounts c;
  SimulatedUserOptions loose;  // the 0.95 rule (the default is 0.99)
  loose.foreshortening_threshold = 0.95;
  ASSERT_TRUE(SimulateUserWithoutCorrections(truth, {0, 1, 2}, loose, &c).ok());
  EXPECT_EQ(c.directions, 1);
  // With a threshold above 0.97 the middle frame needs its own direction: two flips more.
  SimulatedUserOptions strict;
  strict.foreshortening_threshold = 0.99;
  ASSERT_TRUE(SimulateUserWithoutCorrections(truth, {0, 1, 2}, strict, &c).ok());
  EXPECT_EQ(c.directions, 3);
}

TEST(SimulateUser, OffJointBeyondToleranceCostsOneInput) {
  const BodyDimensions body = Table1Body();
  auto truth = StandingFrames(2, body);
  Pose2d a0 = AutomaticFromTruth(truth[0]);
  Pose2d a1 = AutomaticFromTruth(truth[1]);
  // Tolerance for the left wrist = 10% of the lower arm on the image.
  const double tol_px = 0.10 * body.length(Segment::kLeftLowerArm) * truth[0].scale;
  a0.joints_px[Index(Joint::kLeftWrist)].x += 1.5 * tol_px;  // beyond: 1 input
  a1.joints_px[Index(Joint::kRightKnee)].y += 0.5 * tol_px;  // within: 0
  a1.joints_px[Index(Joint::kPelvis)].y += 100.0;            // never corrected
  InputCounts c;
  auto inputs = SimulateUser(truth, {0, 1}, {a0, a1}, body, {}, &c);
  ASSERT_TRUE(inputs.ok()) << inputs.status().message();
  EXPECT_EQ(c.joints, 1);
  EXPECT_EQ(c.orientation, 1);
  EXPECT_EQ(c.total, 2);
  const auto given = inputs->At(0).joints_px;
  ASSERT_EQ(given.size(), 1u);
  ASSERT_TRUE(given.count(Joint::kLeftWrist));
  EXPECT_DOUBLE_EQ(given.at(Joint::kLeftWrist).x, truth[0].joints2d[Index(Joint::kLeftWrist)].x);
  EXPECT_TRUE(inputs->At(1).joints_px.empty());
  // A looser tolerance accepts the wrist.
  SimulatedUserOptions loose;
  loose.occlusion_tolerance = 0.2;
  ASSERT_TRUE(SimulateUser(truth, {0, 1}, {a0, a1}, body, loose, &c).ok());
  EXPECT_EQ(c.joints, 0);
}

TEST(SimulateUser, NonFiniteAutomaticJointIsCorrected) {
  const BodyDimensions body = Table1Body();
  auto truth = StandingFrames(1, body);
  Pose2d a = AutomaticFromTruth(truth[0]);
  a.joints_px[Index(Joint::kNeck)].x = std::nan("");
  InputCounts c;
  ASSERT_TRUE(SimulateUser(truth, {0}, {a}, body, {}, &c).ok());
  EXPECT_EQ(c.joints, 1);
}

TEST(SimulateUser, RejectsBadArguments) {
  const BodyDimensions body = Table1Body();
  auto truth = StandingFrames(3, body);
  const Pose2d a = AutomaticFromTruth(truth[0]);
  InputCounts c;
  EXPECT_FALSE(SimulateUser(truth, {0, 1}, {a}, body, {}, &c).ok());  // size mismatch
  Pose2d image_sided = a;
  image_sided.image_sided = true;
  auto s = SimulateUser(truth, {0}, {image_sided}, body, {}, &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("image-sided"), std::string::npos);
  auto missing = SimulateUserWithoutCorrections(truth, {0, 9}, {}, &c);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("keyframes[1] = 9"), std::string::npos);
  EXPECT_FALSE(SimulateUserWithoutCorrections(truth, {1, 1}, {}, &c).ok());
  auto no_scale = truth;
  no_scale[2].scale = 0.0;
  auto z = SimulateTaylorClicks(no_scale, {0, 2}, body, {});
  ASSERT_FALSE(z.ok());
  EXPECT_NE(z.status().message().find("truth frame 2: scale = 0"), std::string::npos);
  SimulatedUserOptions bad;
  bad.occlusion_tolerance = 0.0;
  auto b = SimulateUserWithoutCorrections(truth, {0}, bad, &c);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("user.occlusion_tolerance = 0"), std::string::npos);
}

TEST(GaussianSampler, DeterministicBySeedAndStandardNormal) {
  GaussianSampler a(42), b(42), other(43);
  bool differs = false;
  for (int i = 0; i < 10; ++i) {
    const double x = a.Next();
    EXPECT_EQ(x, b.Next());
    if (x != other.Next()) differs = true;
  }
  EXPECT_TRUE(differs);
  GaussianSampler g(7);
  const int n = 40000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = g.Next();
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.03);  // standard error 0.005
  EXPECT_NEAR(sd, 1.0, 0.02);
}

TEST(SimulateTaylorClicks, CountsFourteenJointsPerKeyFramePlusDirections) {
  const BodyDimensions body = Table1Body();
  auto truth = StandingFrames(4, body);
  SetSegment(&truth[0], Segment::kLeftLowerLeg, 0.5, NearerEnd::kDistal);
  SetSegment(&truth[3], Segment::kLeftLowerLeg, 0.5, NearerEnd::kProximal);
  truth[3].orientation = BodyOrientation::kRight;
  auto clicks = SimulateTaylorClicks(truth, {0, 1, 3}, body, {});
  ASSERT_TRUE(clicks.ok()) << clicks.status().message();
  EXPECT_EQ(clicks->counts.joints, 3 * 14);
  EXPECT_EQ(clicks->counts.directions, 2);
  EXPECT_EQ(clicks->counts.orientation, 2);  // counted, but not part of the paper's total
  EXPECT_EQ(clicks->counts.total, 3 * 14 + 2);
  ASSERT_EQ(clicks->poses.size(), 3u);
  EXPECT_EQ(clicks->inputs.At(3).direction[Index(Segment::kLeftLowerLeg)], DepthDirection::kAway);
}

TEST(SimulateTaylorClicks, NoiselessClicksReproduceTheTruth) {
  const BodyDimensions body = Table1Body();
  PoseParams p = StandingPose();
  p.set_angle_deg(Segment::kRightUpperArm, 200.0);
  p.set_tilt_deg(Segment::kRightLowerArm, 60.0);
  const FrameTruth t = TruthOf(0, p, body);
  TaylorClickOptions exact;
  exact.click_noise_px = 0.0;
  auto clicks = SimulateTaylorClicks({t}, {0}, body, exact);
  ASSERT_TRUE(clicks.ok());
  const Pose2d& pose = clicks->poses[0];
  EXPECT_FALSE(pose.image_sided);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(glm::length(pose.joints_px[j] - t.joints2d[j]), 0.0, 1e-9) << JointName(JointAt(j));
  }
  const int arm = Index(Segment::kRightUpperArm);
  EXPECT_NEAR(pose.segments[arm].angle_deg, 200.0, 1e-9);
  EXPECT_NEAR(pose.segments[Index(Segment::kRightLowerArm)].foreshortening, 0.5, 1e-9);
  EXPECT_NEAR(pose.height_px, 175.0, 1e-9);
  EXPECT_DOUBLE_EQ(pose.torso_width_ratio, -1.0);
}

TEST(SimulateTaylorClicks, ClickNoiseIsDeterministicBySeed) {
  const BodyDimensions body = Table1Body();
  const auto truth = StandingFrames(5, body);
  TaylorClickOptions o;
  o.click_noise_px = 2.0;
  o.seed = 11;
  auto a = SimulateTaylorClicks(truth, {0, 2, 4}, body, o);
  auto b = SimulateTaylorClicks(truth, {0, 2, 4}, body, o);
  o.seed = 12;
  auto c = SimulateTaylorClicks(truth, {0, 2, 4}, body, o);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  double max_offset = 0.0;
  bool differs = false;
  for (size_t k = 0; k < 3; ++k) {
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_EQ(a->poses[k].joints_px[j], b->poses[k].joints_px[j]);
      if (a->poses[k].joints_px[j] != c->poses[k].joints_px[j]) differs = true;
      max_offset =
          std::max(max_offset, glm::length(a->poses[k].joints_px[j] - truth[0].joints2d[j]));
    }
  }
  EXPECT_TRUE(differs);
  EXPECT_GT(max_offset, 0.1);   // noise is applied
  EXPECT_LT(max_offset, 20.0);  // ~2 px sigma: 10 sigma would be absurd
  TaylorClickOptions bad;
  bad.click_noise_px = -1.0;
  auto e = SimulateTaylorClicks(truth, {0}, body, bad);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("user.click_noise_px = -1"), std::string::npos);
}

}  // namespace
}  // namespace silmocap
