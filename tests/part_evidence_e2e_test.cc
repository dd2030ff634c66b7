// The committed part model (data/models/parts/) on frames of the benchmark's TEST clips, which it
// never trained on: rendered here (synth), segmented by the solver (its silhouette box, as the
// sequence solver will give it), read by the model (solver/evidence), and scored against the
// renderer's part labels.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "core/frame_records.h"
#include "core/image_io.h"
#include "solver/evidence/part_evidence.h"
#include "solver/pipeline/solve_pipeline.h"
#include "solver/segment/frame_source.h"
#include "synth/render_sequence.h"

namespace silmocap {
namespace {

namespace fs = std::filesystem;

const fs::path kTmp =
    fs::temp_directory_path() / ("silmocap_part_evidence_e2e_" + std::to_string(::getpid()));
const std::string kModel = std::string(SILMOCAP_SOURCE_DIR) + "/data/models/parts/parts.onnx";

// The mean over the 10 parts of the IoU (pooled over the scored frames) of the model's part map
// with the renderer's, that the committed model must reach on these frames. Set from what the
// committed model scores here (this test prints it; docs/decisions.md has the figure) less a
// margin for noise between retrainings; an untrained network scores below 0.05. A better model
// should raise it.
constexpr double kMinMeanPartIou = 0.60;
// The same for the 4 limb kinds with left and right taken as one part (upper arm, forearm, thigh,
// shin): the outline of the limbs, whatever their side; set the same way.
constexpr double kMinMeanSideBlindLimbIou = 0.65;
// The fraction of the scored frames whose true orientation class the model's orientation head
// puts first, and of those whose truth faces the camera or turns its back (the forward and
// backward classes) on which it tells the front from the back; set the same way.
constexpr double kMinOrientationAccuracy = 0.75;
constexpr double kMinFrontBackAccuracy = 0.85;
// A frame in this many is scored (the others feed the solver's background).
constexpr int kScoreEvery = 8;

struct Condition {
  const char* clip;
  const char* frames;
  CameraType camera;
  double azimuth_deg;
  const char* background;
};

struct PartCounts {
  std::array<double, kNumPartLabels> intersection{};
  std::array<double, kNumPartLabels> union_{};
  int frames = 0;
  // The orientation head (a model with one): frames with its first class right, and of the
  // frames whose truth is a forward or backward class, those it puts on the right half.
  int orientation_right = 0;
  int front_back_frames = 0;
  int front_back_right = 0;
};

bool IsFrontOrBack(BodyOrientation o) {
  return o != BodyOrientation::kLeft && o != BodyOrientation::kRight;
}

// The label with the performer's left and right limbs taken as one (the left one's label).
int SideBlind(int label) {
  const int right_upper_arm = Index(Segment::kRightUpperArm) + 1;
  const int right_lower_leg = Index(Segment::kRightLowerLeg) + 1;
  if (label == right_upper_arm || label == right_upper_arm + 1) return label - 2;
  if (label == right_lower_leg || label == right_lower_leg - 1) return label - 2;
  return label;
}

void Count(int predicted, int truth, PartCounts* counts) {
  counts->intersection[predicted] += predicted == truth;
  counts->union_[predicted] += 1;
  if (predicted != truth) counts->union_[truth] += 1;
}

double Iou(const PartCounts& c, int label) {
  return c.union_[label] > 0 ? c.intersection[label] / c.union_[label] : 0.0;
}

Status ScoreCondition(const Condition& c,
                      const std::string& dir,
                      PartCounts* counts,
                      PartCounts* side_blind) {
  RenderOptions o;
  o.motion.path = std::string(SILMOCAP_SOURCE_DIR) + "/" + c.clip;
  o.motion.fps = 25.0;
  SILMOCAP_RETURN_IF_ERROR(
      ParseFrameRange(c.frames, &o.motion.start, &o.motion.end, &o.motion.step));
  o.camera.type = c.camera;
  o.camera.azimuth_deg = c.azimuth_deg;
  o.camera.width_px = 320;
  o.camera.height_px = 240;
  o.background =
      c.background[0] == '\0' ? "" : std::string(SILMOCAP_SOURCE_DIR) + "/" + c.background;
  o.noise_sigma = 2.0;
  o.threads = 2;
  o.seed = 17;
  SILMOCAP_RETURN_IF_ERROR(RenderSequence(o, dir).status());
  SILMOCAP_ASSIGN_OR_RETURN(const std::vector<FrameTruth> truth_frames,
                            ReadTruthFile(dir + "/truth.jsonl"));
  SILMOCAP_ASSIGN_OR_RETURN(PartEvidenceModel model, PartEvidenceModel::Load(kModel));
  SILMOCAP_ASSIGN_OR_RETURN(std::unique_ptr<FrameSource> source,
                            FrameSource::Open(dir + "/frames"));
  Status status;
  const SolverOptions solver;
  SILMOCAP_RETURN_IF_ERROR(
      Solve2dSequence(
          *source,
          solver,
          {},
          [&](int frame, const ImageRgb8& image, const ImageGray8& silhouette, const Frame2d& fit) {
            if (!status.ok() || frame % kScoreEvery != 0 || silhouette.empty()) return;
            StatusOr<PartEvidence> e = model.Run(
                image, {fit.box.x, fit.box.y, fit.box.width, fit.box.height}, &silhouette);
            StatusOr<ImageGray8> truth =
                ReadImageGray(fmt::format("{}/parts/{:06d}.png", dir, frame));
            if (!e.ok() || !truth.ok()) {
              status = e.ok() ? truth.status() : e.status();
              return;
            }
            const ImageGray8 labels = e->PartLabels(image.width, image.height);
            for (size_t i = 0; i < labels.pixels.size(); ++i) {
              const int a = labels.pixels[i], b = truth->pixels[i];
              Count(a, b, counts);
              Count(SideBlind(a), SideBlind(b), side_blind);
            }
            ++counts->frames;
            if (e->orientation && frame < static_cast<int>(truth_frames.size())) {
              const std::array<double, kNumOrientations>& p = *e->orientation;
              const BodyOrientation guess =
                  static_cast<BodyOrientation>(std::max_element(p.begin(), p.end()) - p.begin());
              const BodyOrientation true_class = truth_frames[frame].orientation;
              counts->orientation_right += guess == true_class;
              if (IsFrontOrBack(true_class)) {
                ++counts->front_back_frames;
                counts->front_back_right +=
                    FacesCamera(guess) == FacesCamera(true_class) && IsFrontOrBack(guess);
              }
            }
          })
          .status());
  return status;
}

TEST(PartEvidenceEndToEnd, PartMapsMatchTheTruthOnTestSuiteClips) {
  // Two views of two test-suite salsa clips: orthographic from the front-left over a photograph,
  // perspective from behind over a procedural texture.
  const Condition conditions[] = {
      {"data/mocap/corpus/60_02_scaled.bvh",
       "100:148:1",
       CameraType::kOrthographic,
       30.0,
       "data/backgrounds/building.jpg"},
      {"data/mocap/corpus/61_07_scaled.bvh", "200:248:1", CameraType::kPerspective, 200.0, ""},
  };
  PartCounts counts, side_blind;
  for (size_t i = 0; i < std::size(conditions); ++i) {
    const Status s =
        ScoreCondition(conditions[i], (kTmp / std::to_string(i)).string(), &counts, &side_blind);
    ASSERT_TRUE(s.ok()) << s.message();
  }
  fs::remove_all(kTmp);
  ASSERT_GE(counts.frames, 8);
  double mean = 0.0;
  for (int k = 1; k < kNumPartLabels; ++k) {
    mean += Iou(counts, k) / kNumSegments;
    std::printf("part %d (%s): IoU %.3f\n",
                k,
                std::string(SegmentName(SegmentAt(k - 1))).c_str(),
                Iou(counts, k));
  }
  double limbs = 0.0;
  for (const Segment s : {Segment::kLeftUpperArm,
                          Segment::kLeftLowerArm,
                          Segment::kLeftUpperLeg,
                          Segment::kLeftLowerLeg}) {
    limbs += Iou(side_blind, Index(s) + 1) / 4.0;
  }
  std::printf(
      "mean part IoU over %d frames: %.3f; limbs, side-blind: %.3f\n", counts.frames, mean, limbs);
  EXPECT_GE(mean, kMinMeanPartIou);
  EXPECT_GE(limbs, kMinMeanSideBlindLimbIou);
  ASSERT_GT(counts.front_back_frames, 0);
  const double orientation = static_cast<double>(counts.orientation_right) / counts.frames;
  const double front_back = static_cast<double>(counts.front_back_right) / counts.front_back_frames;
  std::printf("orientation head: %.3f of %d frames in class; front / back right on %.3f of %d\n",
              orientation,
              counts.frames,
              front_back,
              counts.front_back_frames);
  EXPECT_GE(orientation, kMinOrientationAccuracy);
  EXPECT_GE(front_back, kMinFrontBackAccuracy);
}

}  // namespace
}  // namespace silmocap
