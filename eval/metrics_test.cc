#include "eval/metrics.h"

#include <cmath>
#include <set>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "eval/eval_test_util.h"

namespace silmocap {
namespace {

using eval_test::PerfectSolve;
using eval_test::StandingPose;
using eval_test::TruthOf;

double Get(const std::vector<std::pair<std::string, double>>& flat, const std::string& name) {
  for (const auto& [k, v] : flat) {
    if (k == name) return v;
  }
  ADD_FAILURE() << "missing metric " << name;
  return std::nan("");
}

// A short walk-like sequence: the arms swing and the left lower arm tilts toward the camera.
std::vector<FrameTruth> Sequence(int n, const BodyDimensions& body) {
  std::vector<FrameTruth> truth;
  for (int i = 0; i < n; ++i) {
    PoseParams p = StandingPose();
    p.set_angle_deg(Segment::kLeftUpperArm, 260.0 + 4.0 * i);
    p.set_angle_deg(Segment::kRightUpperArm, 280.0 - 4.0 * i);
    p.set_tilt_deg(Segment::kLeftLowerArm, 40.0);
    p.set_pelvis({0.01 * i, 0.0, -5.0});
    truth.push_back(TruthOf(i, p, body));
  }
  return truth;
}

TEST(ComputeSequenceMetrics, OrientationAccuracyAndJointLimitViolations) {
  const BodyDimensions body = Table1Body();
  const auto truth = Sequence(4, body);
  std::vector<SolvedFrame> solved;
  for (const auto& t : truth) solved.push_back(PerfectSolve(t));
  auto m = ComputeSequenceMetrics(truth, solved, body);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_DOUBLE_EQ(m->all.orientation_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(m->all.joint_limit_violation_rate, 0.0);

  // Frame 1 faces away (yaw + 180: another class). Frame 2's left shank points 60 degrees
  // forward of the straight thigh (a knee flexes backward only): facing the camera (yaw 0),
  // forward is +z, i.e. a positive tilt (core/pose.h). One frame of four each.
  solved[1].params.torso_yaw_deg() += 180.0;
  solved[2].params.set_tilt_deg(Segment::kLeftLowerLeg, 60.0);
  m = ComputeSequenceMetrics(truth, solved, body);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_DOUBLE_EQ(m->all.orientation_accuracy, 0.75);
  EXPECT_FALSE(m->frames[1].orientation_correct);
  EXPECT_TRUE(m->frames[0].orientation_correct);
  EXPECT_DOUBLE_EQ(m->all.joint_limit_violation_rate, 0.25);
  EXPECT_GT(m->frames[2].joint_limit_excess_deg, 1.0);
  EXPECT_NEAR(m->frames[0].joint_limit_excess_deg, 0.0, 1e-9);
  const auto flat = Flatten(*m);
  EXPECT_DOUBLE_EQ(Get(flat, "orientation_accuracy"), 0.75);
  EXPECT_DOUBLE_EQ(Get(flat, "joint_limit_violation_rate"), 0.25);
  // The yaw error: 180 on the flipped frame, 0 elsewhere (the shank does not turn the torso).
  EXPECT_NEAR(m->frames[1].torso_yaw_err_deg, 180.0, 1e-9);
  EXPECT_NEAR(m->frames[0].torso_yaw_err_deg, 0.0, 1e-9);
  EXPECT_NEAR(Get(flat, "torso_yaw_err_deg.mean"), 45.0, 1e-9);
  EXPECT_NEAR(Get(flat, "torso_yaw_err_deg.median"), 0.0, 1e-9);
}

TEST(ComputeErrorStats, HandComputedQuantiles) {
  ErrorStats s = ComputeErrorStats({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.p95, 3.85, 1e-12);  // position 0.95 * 3 = 2.85 between 3 and 4
  ErrorStats empty = ComputeErrorStats({});
  EXPECT_EQ(empty.count, 0);
  EXPECT_TRUE(std::isnan(empty.mean));
}

TEST(ComputeSequenceMetrics, IdenticalPosesGiveZeroErrors) {
  const BodyDimensions body = Table1Body();
  const auto truth = Sequence(5, body);
  std::vector<SolvedFrame> solved;
  for (const auto& t : truth) solved.push_back(PerfectSolve(t, t.frame % 2 == 0));
  auto m = ComputeSequenceMetrics(truth, solved, body);
  ASSERT_TRUE(m.ok()) << m.status().message();
  for (const SubsetMetrics* s : {&m->all, &m->keyframes}) {
    EXPECT_NEAR(s->joint2d_err_px.p95, 0.0, 1e-9);
    EXPECT_NEAR(s->angle2d_err_deg.p95, 0.0, 1e-6);
    EXPECT_NEAR(s->mpjae_deg.p95, 0.0, 1e-5);
    EXPECT_NEAR(s->pa_mpjpe_pct_height.p95, 0.0, 1e-6);
    EXPECT_DOUBLE_EQ(s->pck_005, 1.0);
    EXPECT_DOUBLE_EQ(s->pck_010, 1.0);
    EXPECT_GT(s->depth_dir_count, 0);  // the tilted left lower arm
    EXPECT_DOUBLE_EQ(s->depth_dir_error_rate, 0.0);
    EXPECT_DOUBLE_EQ(s->lr_swap_rate, 0.0);
    EXPECT_NEAR(s->accel_err_pct_height, 0.0, 1e-9);
    EXPECT_EQ(s->missed_frames, 0);
  }
  EXPECT_EQ(m->all.frames, 5);
  EXPECT_EQ(m->keyframes.frames, 3);
  EXPECT_EQ(m->all.depth_dir_count, 5);
  EXPECT_EQ(m->frames.size(), 5u);
}

TEST(ComputeSequenceMetrics, PaMpjpeIgnoresTranslationRotationAndScale) {
  const BodyDimensions body = Table1Body();
  const auto truth = Sequence(3, body);
  const glm::dmat3 rot(
      glm::rotate(glm::dmat4(1.0), glm::radians(50.0), glm::normalize(glm::dvec3(0.3, 1.0, 0.2))));
  std::vector<SolvedFrame> translated, similar;
  for (const auto& t : truth) {
    SolvedFrame a = PerfectSolve(t);
    SolvedFrame b = PerfectSolve(t);
    for (int j = 0; j < kNumJoints; ++j) {
      a.joints3d[j] += glm::dvec3(0.4, -1.0, 2.0);
      b.joints3d[j] = 1.7 * (rot * t.joints3d[j]) + glm::dvec3(-3.0, 0.5, 1.0);
    }
    translated.push_back(a);
    similar.push_back(b);
  }
  auto mt = ComputeSequenceMetrics(truth, translated, body);
  auto ms = ComputeSequenceMetrics(truth, similar, body);
  ASSERT_TRUE(mt.ok() && ms.ok());
  EXPECT_NEAR(mt->all.pa_mpjpe_pct_height.p95, 0.0, 1e-9);
  EXPECT_NEAR(ms->all.pa_mpjpe_pct_height.p95, 0.0, 1e-9);
  // A rotation does change segment directions: MPJAE is not invariant to it.
  EXPECT_GT(ms->all.mpjae_deg.mean, 10.0);
  EXPECT_NEAR(mt->all.mpjae_deg.p95, 0.0, 1e-5);
}

TEST(ComputeSequenceMetrics, MpjaeOfOneSegmentRotatedThirtyDegrees) {
  const BodyDimensions body = Table1Body();
  PoseParams p = StandingPose();
  const FrameTruth t = TruthOf(0, p, body);
  PoseParams q = p;
  q.set_tilt_deg(Segment::kRightLowerLeg, 30.0);
  SolvedFrame s = PerfectSolve(t);
  s.joints3d = ForwardKinematics(q, body);
  auto m = ComputeSequenceMetrics({t}, {s}, body);
  ASSERT_TRUE(m.ok());
  const int leg = Index(Segment::kRightLowerLeg);
  EXPECT_NEAR(m->all.segment[leg].mpjae_deg.mean, 30.0, 1e-9);
  EXPECT_NEAR(m->all.segment[Index(Segment::kLeftLowerLeg)].mpjae_deg.mean, 0.0, 1e-9);
  EXPECT_NEAR(m->frames[0].mpjae_deg, 3.0, 1e-9);  // mean over the 10 segments
  EXPECT_NEAR(m->all.mpjae_deg.mean, 3.0, 1e-9);
  const auto flat = Flatten(*m);
  EXPECT_NEAR(Get(flat, "segment.right_lower_leg.mpjae_deg.mean"), 30.0, 1e-9);
  // The estimate's lower leg now points toward the camera but the truth is unforeshortened, so
  // no depth direction is counted.
  EXPECT_EQ(m->all.depth_dir_count, 0);
  EXPECT_TRUE(std::isnan(m->all.depth_dir_error_rate));
}

TEST(ComputeSequenceMetrics, PckOnConstructedOffsetsAndMissedFrame) {
  const BodyDimensions body = Table1Body();
  // Height on the image = 1.75 m * 100 px/m = 175 px: 5% = 8.75 px, 10% = 17.5 px.
  ASSERT_NEAR(body.Height() * eval_test::kScale, 175.0, 1e-9);
  const FrameTruth t0 = TruthOf(0, StandingPose(), body);
  const FrameTruth t1 = TruthOf(1, StandingPose(), body);
  SolvedFrame s0 = PerfectSolve(t0);
  s0.joints2d[0].x += 5.0;   // within 5%
  s0.joints2d[1].y += 8.0;   // within 5%
  s0.joints2d[2].x -= 12.0;  // within 10% only
  s0.joints2d[3].y -= 17.0;  // within 10% only
  s0.joints2d[4].x += 30.0;  // outside both
  SolvedFrame s1 = PerfectSolve(t1);
  s1.status = FrameStatus::kNoPerformer;
  auto m = ComputeSequenceMetrics({t0, t1}, {s0, s1}, body);
  ASSERT_TRUE(m.ok());
  // The missed frame's 15 joints stay in the denominator as incorrect.
  EXPECT_DOUBLE_EQ(m->all.pck_005, 12.0 / 30.0);
  EXPECT_DOUBLE_EQ(m->all.pck_010, 14.0 / 30.0);
  EXPECT_EQ(m->all.missed_frames, 1);
  EXPECT_EQ(m->all.no_performer_frames, 1);
  EXPECT_DOUBLE_EQ(m->all.miss_rate, 0.5);
  // ... but contributes no 2D error samples.
  EXPECT_EQ(m->all.joint2d_err_px.count, 15);
  EXPECT_NEAR(m->all.joint2d_err_px.mean, (5.0 + 8.0 + 12.0 + 17.0 + 30.0) / 15.0, 1e-9);
  EXPECT_NEAR(m->frames[0].joint2d_err_pct_height, 100.0 * (72.0 / 15.0) / 175.0, 1e-9);
  EXPECT_DOUBLE_EQ(m->frames[0].pck_005, 12.0 / 15.0);
  EXPECT_FALSE(m->frames[1].scored);
  EXPECT_EQ(m->frames[1].status, "no_performer");
  EXPECT_TRUE(std::isnan(m->frames[1].mpjae_deg));
}

TEST(ComputeSequenceMetrics, InPlaneAngleErrorWraps) {
  const BodyDimensions body = Table1Body();
  PoseParams p = StandingPose();
  p.set_angle_deg(Segment::kLeftUpperArm, 1.0);  // arm pointing right, slightly up
  const FrameTruth t = TruthOf(0, p, body);
  SolvedFrame s = PerfectSolve(t);
  // Estimated arm at 359 deg: 2 degrees away, not 358. Move the elbow and everything below it.
  PoseParams q = p;
  q.set_angle_deg(Segment::kLeftUpperArm, 359.0);
  const auto joints_q = ForwardKinematics(q, body);
  for (int j = 0; j < kNumJoints; ++j) s.joints2d[j] = eval_test::ProjectOrtho(joints_q[j]);
  auto m = ComputeSequenceMetrics({t}, {s}, body);
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR(m->all.segment[Index(Segment::kLeftUpperArm)].angle2d_err_deg.mean, 2.0, 1e-9);
  EXPECT_NEAR(m->all.segment[Index(Segment::kLeftLowerArm)].angle2d_err_deg.mean, 0.0, 1e-9);
}

TEST(ComputeSequenceMetrics, DepthDirectionErrorOnlyWhereForeshortened) {
  const BodyDimensions body = Table1Body();
  PoseParams p = StandingPose();
  p.set_tilt_deg(Segment::kLeftUpperLeg, 40.0);   // foreshortening cos 40 = 0.77
  p.set_tilt_deg(Segment::kRightUpperLeg, 10.0);  // cos 10 = 0.985: not counted at 0.95
  FrameTruth t = TruthOf(0, p, body);
  // A foreshortened head whose nearer end the estimate gets wrong is never counted.
  t.segments[Index(Segment::kHead)].foreshortening = 0.5;
  t.segments[Index(Segment::kHead)].nearer_end = NearerEnd::kDistal;
  PoseParams q = p;
  q.set_tilt_deg(Segment::kLeftUpperLeg, -40.0);   // wrong nearer end
  q.set_tilt_deg(Segment::kRightUpperLeg, -10.0);  // also wrong, but not counted
  SolvedFrame s = PerfectSolve(t);
  s.joints3d = ForwardKinematics(q, body);
  MetricsOptions at_095;  // the rule this test is written for (the default is 0.99)
  at_095.foreshortening_threshold = 0.95;
  auto m = ComputeSequenceMetrics({t}, {s}, body, at_095);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->all.depth_dir_count, 1);
  EXPECT_EQ(m->all.depth_dir_errors, 1);
  EXPECT_DOUBLE_EQ(m->all.depth_dir_error_rate, 1.0);
  EXPECT_DOUBLE_EQ(m->all.segment[Index(Segment::kLeftUpperLeg)].depth_dir_error_rate, 1.0);
  EXPECT_TRUE(std::isnan(m->all.segment[Index(Segment::kHead)].depth_dir_error_rate));
  // A stricter threshold excludes the 0.77 segment too; a looser one includes the 0.985 one.
  MetricsOptions strict;
  strict.foreshortening_threshold = 0.5;
  auto ms = ComputeSequenceMetrics({t}, {s}, body, strict);
  ASSERT_TRUE(ms.ok());
  EXPECT_EQ(ms->all.depth_dir_count, 0);
  MetricsOptions loose;
  loose.foreshortening_threshold = 0.99;
  auto ml = ComputeSequenceMetrics({t}, {s}, body, loose);
  ASSERT_TRUE(ml.ok());
  EXPECT_EQ(ml->all.depth_dir_count, 2);
  EXPECT_EQ(ml->all.depth_dir_errors, 2);
}

TEST(ComputeSequenceMetrics, SwappedArmsCountAsTwoSwappedLimbs) {
  const BodyDimensions body = Table1Body();
  PoseParams p = StandingPose();
  p.set_angle_deg(Segment::kLeftUpperArm, 0.0);  // left arm (image right) raised sideways
  p.set_angle_deg(Segment::kLeftLowerArm, 0.0);
  const FrameTruth t = TruthOf(0, p, body);
  SolvedFrame s = PerfectSolve(t);
  for (Joint j : {Joint::kLeftShoulder, Joint::kLeftElbow, Joint::kLeftWrist}) {
    std::swap(s.joints3d[Index(j)], s.joints3d[Index(MirrorJoint(j))]);
  }
  auto m = ComputeSequenceMetrics({t}, {s}, body);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->all.lr_swap_count, 2);
  EXPECT_EQ(m->all.lr_limb_count, 4);
  EXPECT_DOUBLE_EQ(m->all.lr_swap_rate, 0.5);
  EXPECT_EQ(m->frames[0].lr_swaps, 2);
}

TEST(ComputeSequenceMetrics, AccelerationErrorOfOneJitteredFrame) {
  const BodyDimensions body = Table1Body();
  const auto truth = Sequence(3, body);
  std::vector<SolvedFrame> solved;
  for (const auto& t : truth) solved.push_back(PerfectSolve(t));
  // A constant offset of everything is removed by the root alignment...
  for (auto& s : solved) {
    for (auto& j : s.joints3d) j += glm::dvec3(0.0, 0.0, 0.3);
  }
  // ...but a 1 cm jump of one wrist on the middle frame gives a second difference of 2 cm.
  solved[1].joints3d[Index(Joint::kLeftWrist)].x += 0.01;
  auto m = ComputeSequenceMetrics(truth, solved, body);
  ASSERT_TRUE(m.ok());
  // Mean over the 14 non-root joints, one triple (frames 0, 1, 2).
  EXPECT_NEAR(m->all.accel_err_pct_height, 100.0 * (0.02 / 14.0) / body.Height(), 1e-9);
}

TEST(ComputeSequenceMetrics, FootSkateIsTheHorizontalDriftOfAGroundedAnkle) {
  const BodyDimensions body = Table1Body();
  auto truth = Sequence(4, body);  // the pelvis, and so both ankles, slide 1 cm per frame in x
  std::vector<SolvedFrame> solved;
  for (const auto& t : truth) solved.push_back(PerfectSolve(t));
  // The true right ankle leaves the ground (5 cm up) after frame 0: no right pair counts.
  for (int t = 1; t < 4; ++t) truth[t].joints3d[Index(Joint::kRightAnkle)].y += 0.05;
  // The estimated left ankle also moves 3 cm in depth on the last frame: its three pairs drift
  // 1 cm, 1 cm and hypot(1, 3) cm.
  solved[3].joints3d[Index(Joint::kLeftAnkle)].z += 0.03;
  auto m = ComputeSequenceMetrics(truth, solved, body);
  ASSERT_TRUE(m.ok()) << m.status().message();
  const double expected = 100.0 * (0.01 + 0.01 + std::hypot(0.01, 0.03)) / 3.0 / body.Height();
  EXPECT_NEAR(m->all.foot_skate_pct_height, expected, 1e-9);
  // Without any grounded pair it is NaN.
  for (auto& t : truth) t.joints3d[Index(Joint::kLeftAnkle)].y += 0.05 * t.frame;
  m = ComputeSequenceMetrics(truth, solved, body);
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE(std::isnan(m->all.foot_skate_pct_height));
}

TEST(ComputeSequenceMetrics, KeyFrameSubsetSeesOnlyKeyFrames) {
  const BodyDimensions body = Table1Body();
  const auto truth = Sequence(4, body);
  std::vector<SolvedFrame> solved;
  for (const auto& t : truth) solved.push_back(PerfectSolve(t, t.frame == 0 || t.frame == 3));
  // Errors only on the interpolated frames: the right ankle is 7 px off.
  solved[1].joints2d[Index(Joint::kRightAnkle)].x += 7.0;
  solved[2].joints2d[Index(Joint::kRightAnkle)].y -= 7.0;
  auto m = ComputeSequenceMetrics(truth, solved, body);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->keyframes.frames, 2);
  EXPECT_NEAR(m->keyframes.joint2d_err_px.mean, 0.0, 1e-9);
  EXPECT_NEAR(m->all.joint2d_err_px.mean, 14.0 / 60.0, 1e-9);
  const auto& ankle = m->all.segment[Index(Segment::kRightLowerLeg)].joint2d_err_pct_height;
  EXPECT_EQ(ankle.count, 4);
  EXPECT_NEAR(ankle.mean, 100.0 * (14.0 / 4.0) / 175.0, 1e-9);
  const auto flat = Flatten(*m);
  EXPECT_NEAR(
      Get(flat, "keyframes.segment.right_lower_leg.joint2d_err_pct_height.mean"), 0.0, 1e-9);
}

TEST(ComputeSequenceMetrics, RejectsMismatchedFrames) {
  const BodyDimensions body = Table1Body();
  const auto truth = Sequence(2, body);
  SolvedFrame stray = PerfectSolve(truth[0]);
  stray.frame = 7;
  auto m = ComputeSequenceMetrics(truth, {stray}, body);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find('7'), std::string::npos);
  auto dup = ComputeSequenceMetrics(truth, {PerfectSolve(truth[0]), PerfectSolve(truth[0])}, body);
  EXPECT_FALSE(dup.ok());
  MetricsOptions bad;
  bad.foreshortening_threshold = 1.5;
  auto b = ComputeSequenceMetrics(truth, {}, body, bad);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("foreshortening_threshold = 1.5"), std::string::npos);
}

TEST(ComputeSequenceMetrics, MissingSolvedFramesAreMisses) {
  const BodyDimensions body = Table1Body();
  const auto truth = Sequence(4, body);
  auto m = ComputeSequenceMetrics(truth, {PerfectSolve(truth[0])}, body);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->all.missed_frames, 3);
  EXPECT_EQ(m->frames[2].status, "missing");
  EXPECT_DOUBLE_EQ(m->all.pck_005, 0.25);
}

TEST(CompareMasks, HandCountedIoU) {
  // 4x4: truth = left half (8 px), estimate = top half (8 px); overlap = top-left 2x2 (4 px).
  ImageGray8 truth(4, 4), est(4, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      if (x < 2) truth.at(x, y) = 255;
      if (y < 2) est.at(x, y) = 255;
    }
  }
  auto s = CompareMasks(est, truth);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->true_positive, 4);
  EXPECT_EQ(s->false_positive, 4);
  EXPECT_EQ(s->false_negative, 4);
  EXPECT_DOUBLE_EQ(s->iou, 4.0 / 12.0);
  EXPECT_DOUBLE_EQ(s->precision, 0.5);
  EXPECT_DOUBLE_EQ(s->recall, 0.5);
  EXPECT_DOUBLE_EQ(s->f_measure, 0.5);

  // Estimate = one extra pixel beyond the truth: precision 8/9, recall 1.
  ImageGray8 grown = truth;
  grown.at(2, 0) = 1;
  auto g = CompareMasks(grown, truth);
  ASSERT_TRUE(g.ok());
  EXPECT_DOUBLE_EQ(g->iou, 8.0 / 9.0);
  EXPECT_DOUBLE_EQ(g->recall, 1.0);
  EXPECT_DOUBLE_EQ(g->f_measure, 2.0 * (8.0 / 9.0) / (8.0 / 9.0 + 1.0));

  auto empty = CompareMasks(ImageGray8(3, 3), ImageGray8(3, 3));
  ASSERT_TRUE(empty.ok());
  EXPECT_DOUBLE_EQ(empty->iou, 1.0);
  auto miss = CompareMasks(ImageGray8(4, 4), truth);
  ASSERT_TRUE(miss.ok());
  EXPECT_DOUBLE_EQ(miss->iou, 0.0);
  EXPECT_DOUBLE_EQ(miss->f_measure, 0.0);
}

TEST(CompareMasks, SizeMismatchIsAnError) {
  auto s = CompareMasks(ImageGray8(4, 4), ImageGray8(4, 5));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("4x5"), std::string::npos);
  ImageGray8 broken(4, 4);
  broken.pixels.resize(3);
  EXPECT_FALSE(CompareMasks(broken, ImageGray8(4, 4)).ok());
}

TEST(Flatten, StableNamesIncludingTheHarnessKeys) {
  const BodyDimensions body = Table1Body();
  const auto truth = Sequence(3, body);
  std::vector<SolvedFrame> solved;
  for (const auto& t : truth) solved.push_back(PerfectSolve(t));
  solved[1].time_ms = 30.0;
  solved[0].time_ms = 10.0;
  auto m = ComputeSequenceMetrics(truth, solved, body);
  ASSERT_TRUE(m.ok());
  AddSilhouetteScores({MaskScores{1, 0, 1, 0.5, 1.0, 0.5, 2.0 / 3.0}}, &*m);
  SetUserInputs(InputCounts{1, 52, 7, 60}, 290, &*m);
  const auto flat = Flatten(*m);
  std::set<std::string> names;
  for (const auto& [k, v] : flat) EXPECT_TRUE(names.insert(k).second) << "duplicate " << k;
  for (const char* required : {"joint2d_err_pct_height.median",
                               "mpjae_deg.mean",
                               "pa_mpjpe_pct_height.mean",
                               "pck_0.05",
                               "pck_0.10",
                               "angle2d_err_deg.mean",
                               "depth_dir_error_rate",
                               "lr_swap_rate",
                               "accel_err_pct_height",
                               "foot_skate_pct_height",
                               "silhouette_iou.mean",
                               "time_ms_per_frame",
                               "segment.left_upper_arm.mpjae_deg.mean",
                               "keyframes.mpjae_deg.mean",
                               "inputs",
                               "input_ratio"}) {
    EXPECT_TRUE(names.count(required)) << required;
  }
  EXPECT_DOUBLE_EQ(Get(flat, "time_ms_per_frame"), 40.0 / 3.0);
  EXPECT_DOUBLE_EQ(Get(flat, "silhouette_iou.mean"), 0.5);
  EXPECT_DOUBLE_EQ(Get(flat, "inputs"), 60.0);
  EXPECT_DOUBLE_EQ(Get(flat, "input_ratio"), 60.0 / 290.0);
  // Same order for another sequence.
  auto m2 = ComputeSequenceMetrics(Sequence(6, body), {}, body);
  ASSERT_TRUE(m2.ok());
  const auto flat2 = Flatten(*m2);
  ASSERT_EQ(flat.size(), flat2.size());
  for (size_t i = 0; i < flat.size(); ++i) EXPECT_EQ(flat[i].first, flat2[i].first);
  const auto row = Flatten(m->frames[0]);
  EXPECT_EQ(row.front().first, "frame");
  EXPECT_EQ(row.size(), 16u);
  EXPECT_EQ(row[row.size() - 4].first, "orientation_correct");
  EXPECT_EQ(row[row.size() - 3].first, "torso_yaw_err_deg");
  EXPECT_EQ(row[row.size() - 2].first, "joint_limit_excess_deg");
}

}  // namespace
}  // namespace silmocap
