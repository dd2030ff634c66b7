// The part network as the sequence solver's cue (issue 21 item 4) end to end: a short clip of a
// test-suite salsa in which the right forearm is held across the chest (CMU 60_02, 2.4 s from
// frame 50; the model never trained on it), rendered (synth), solved by `solve`'s library call
// with solver.sequence.part_evidence off and on, and the crossing forearm's 2D angle scored
// against the renderer's truth.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/frame_records.h"
#include "core/orientation.h"
#include "core/pose2d.h"
#include "solver/pipeline/solve_video.h"
#include "synth/render_sequence.h"

namespace silmocap {
namespace {

namespace fs = std::filesystem;

const fs::path kTmp =
    fs::temp_directory_path() / ("silmocap_part_cue_e2e_" + std::to_string(::getpid()));
const std::string kModel = std::string(SILMOCAP_SOURCE_DIR) + "/data/models/parts/parts.onnx";

// Whether image point `p` lies over the torso of a frame's true 2D joints: within 0.8 of half the
// shoulders' distance of the pelvis-neck axis, between 10% and 95% of the way up it.
bool OverTorso(const std::array<glm::dvec2, kNumJoints>& j, const glm::dvec2& p) {
  const glm::dvec2 pelvis = j[Index(Joint::kPelvis)], neck = j[Index(Joint::kNeck)];
  const glm::dvec2 axis = neck - pelvis;
  const double along = glm::dot(p - pelvis, axis) / glm::dot(axis, axis);
  if (along < 0.1 || along > 0.95) return false;
  const double half =
      0.5 * glm::length(j[Index(Joint::kLeftShoulder)] - j[Index(Joint::kRightShoulder)]);
  return glm::length(p - (pelvis + along * axis)) < 0.8 * half;
}

double ForearmAngleDeg(const std::array<glm::dvec2, kNumJoints>& j, bool left) {
  return ImageAngleDeg(j[Index(left ? Joint::kLeftElbow : Joint::kRightElbow)],
                       j[Index(left ? Joint::kLeftWrist : Joint::kRightWrist)]);
}

struct ForearmErrors {
  double sided_deg = 0.0;   // median over the crossing frames: the estimate's forearm of that side
  double either_deg = 0.0;  // the same, the nearer of the estimate's two forearms
  int frames = 0;
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

ForearmErrors Score(const std::vector<FrameTruth>& truth, const std::vector<SolvedFrame>& solved) {
  std::vector<double> sided, either;
  for (size_t t = 0; t < truth.size() && t < solved.size(); ++t) {
    for (const bool left : {false, true}) {
      const auto& j = truth[t].joints2d;
      if (!OverTorso(j, j[Index(left ? Joint::kLeftWrist : Joint::kRightWrist)])) continue;
      const double true_deg = ForearmAngleDeg(j, left);
      if (solved[t].status != FrameStatus::kOk) {
        sided.push_back(180.0);
        either.push_back(180.0);
        continue;
      }
      const double same =
          std::abs(WrapDeg180(ForearmAngleDeg(solved[t].joints2d, left) - true_deg));
      const double other =
          std::abs(WrapDeg180(ForearmAngleDeg(solved[t].joints2d, !left) - true_deg));
      sided.push_back(same);
      either.push_back(std::min(same, other));
    }
  }
  return {Median(sided), Median(either), static_cast<int>(sided.size())};
}

StatusOr<std::vector<SolvedFrame>> Solve(const std::string& model, const std::string& out) {
  VideoSolveOptions o;
  o.input = (kTmp / "render" / "frames").string();
  o.out_dir = out;
  o.write_overlays = false;
  o.solver.sequence.part_evidence.model = model;
  SILMOCAP_RETURN_IF_ERROR(SolveVideo(o, {}).status());
  return ReadPosesFile(out + "/poses.jsonl");
}

// Issue 21's test: with the part network's evidence, the crossing forearm's 2D angle error (the
// estimate's forearm of the same side, as the benchmark scores it) is less than half of what it
// is without.
//
// With the model of 2026-12-24 (data/models/parts/MODEL.md) and its use in the orientation
// pass, the same-side median error goes 127 -> 41 deg over 35 frame-forearms; the trial model of
// 2026-12-23 went 127 -> 135 (docs/decisions.md).
TEST(PartCueEndToEnd, ForearmAcrossTheChestIsFoundWithThePartNetwork) {
  fs::remove_all(kTmp);
  RenderOptions r;
  r.motion.path = std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/corpus/60_02_scaled.bvh";
  r.motion.fps = 25.0;
  r.motion.start = 50;
  r.motion.end = 110;
  r.camera.type = CameraType::kOrthographic;
  r.camera.azimuth_deg = 0.0;  // in front: the forearm is over the torso, inside the silhouette
  r.camera.width_px = 320;
  r.camera.height_px = 240;
  r.noise_sigma = 2.0;
  r.threads = 2;
  r.seed = 17;
  const StatusOr<RenderSummary> rendered = RenderSequence(r, (kTmp / "render").string());
  ASSERT_TRUE(rendered.ok()) << rendered.status().message();
  StatusOr<std::vector<FrameTruth>> truth =
      ReadTruthFile((kTmp / "render" / "truth.jsonl").string());
  ASSERT_TRUE(truth.ok()) << truth.status().message();

  StatusOr<std::vector<SolvedFrame>> without = Solve("none", (kTmp / "without").string());
  ASSERT_TRUE(without.ok()) << without.status().message();
  StatusOr<std::vector<SolvedFrame>> with = Solve(kModel, (kTmp / "with").string());
  ASSERT_TRUE(with.ok()) << with.status().message();
  const ForearmErrors a = Score(*truth, *without), b = Score(*truth, *with);
  std::printf(
      "crossing forearm over %d frame-forearms: 2D angle error median, same side %.1f -> "
      "%.1f deg, either forearm %.1f -> %.1f deg (without -> with the part network)\n",
      a.frames,
      a.sided_deg,
      b.sided_deg,
      a.either_deg,
      b.either_deg);
  ASSERT_GE(a.frames, 20) << "the clip must hold a forearm across the chest";
  fs::remove_all(kTmp);
  EXPECT_LT(b.sided_deg, 0.5 * a.sided_deg);
}

}  // namespace
}  // namespace silmocap
