// End to end: render a short walk (synth), solve it (solver), score the 2D joints against the
// renderer's truth; and the `silmocap solve` CLI on good and bad input.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/frame_records.h"
#include "core/image_io.h"
#include "core/pose2d.h"
#include "core/user_inputs.h"
#include "solver/lift/lift3d.h"
#include "solver/pipeline/solve_pipeline.h"
#include "solver/pipeline/tracked_solve.h"
#include "solver/segment/frame_source.h"
#include "synth/render_sequence.h"

namespace silmocap {
namespace {

namespace fs = std::filesystem;

// One folder per test process: ctest runs each test in its own process, in parallel, and every
// process renders its own copy in SetUpTestSuite.
const fs::path kTmp =
    fs::temp_directory_path() / ("silmocap_solve_e2e_" + std::to_string(::getpid()));

// One short orthographic render of CMU 131_01 (walk, 25 fps) shared by the tests below.
class SolveEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(kTmp);
    RenderOptions o;
    o.motion.path = std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/131_01.bvh";
    o.motion.fps = 25.0;
    o.motion.start = 0;
    // 40 frames spread over 4.8 s of the walk (every 3rd frame at 25 fps): over a contiguous
    // 0.8 s the walker covers too little ground for the background warm-up to see the pixels
    // behind it, and the background absorbs the performer (silhouette height fell to 28 px of
    // 159 px by frame 9 in that setting).
    o.motion.end = 120;
    o.motion.step = 3;
    o.camera.type = CameraType::kOrthographic;
    // Profile: the walker crosses the frame, so the background warm-up sees every pixel free.
    o.camera.azimuth_deg = 90.0;
    o.camera.width_px = 320;
    o.camera.height_px = 240;
    o.threads = 2;
    o.seed = 3;
    StatusOr<RenderSummary> r = RenderSequence(o, (kTmp / "render").string());
    render_status_ = r.ok() ? Status::Ok() : r.status();
    body_height_m_ = o.body_height_m;
  }
  static void TearDownTestSuite() { fs::remove_all(kTmp); }

  static Status render_status_;
  static double body_height_m_;
};
Status SolveEndToEnd::render_status_;
double SolveEndToEnd::body_height_m_ = 1.75;

int RunCli(const std::string& args, std::string* output) {
  const std::string log = (kTmp / "cli.log").string();
  const std::string cmd =
      std::string(SILMOCAP_BINARY_DIR) + "/silmocap " + args + " > " + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  output->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return rc;
}

TEST_F(SolveEndToEnd, VisibleJointsWithin5PercentOfHeightIn2dAndLiftedWithin8In3d) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  StatusOr<std::vector<FrameTruth>> truth =
      ReadTruthFile((kTmp / "render" / "truth.jsonl").string());
  ASSERT_TRUE(truth.ok()) << truth.status().message();
  StatusOr<std::unique_ptr<FrameSource>> source =
      FrameSource::Open((kTmp / "render" / "frames").string());
  ASSERT_TRUE(source.ok()) << source.status().message();
  SolverOptions options;
  options.background.warmup_frames = 40;
  int observed = 0;
  StatusOr<std::vector<Frame2d>> frames = Solve2dSequence(
      **source, options, {}, [&](int, const ImageRgb8&, const ImageGray8& mask, const Frame2d& f) {
        ++observed;
        if (f.status == FrameStatus::kOk) {
          EXPECT_FALSE(mask.empty());
        }
      });
  ASSERT_TRUE(frames.ok()) << frames.status().message();
  ASSERT_EQ(frames->size(), truth->size());
  EXPECT_EQ(observed, static_cast<int>(truth->size()));

  // 2D error of the automatic fit per joint, on the joints whose segments are all at least 80%
  // visible in the render (a joint of a hidden segment cannot be read off the silhouette), sides
  // from the true orientation (the 2D stage cannot tell left from right, Sec. 3.3; the user's
  // orientation does).
  std::vector<double> errors;
  int fitted = 0;
  int candidates = 0;
  for (size_t i = 0; i < frames->size(); ++i) {
    const FrameTruth& t = (*truth)[i];
    ASSERT_EQ((*frames)[i].status, FrameStatus::kOk)
        << "frame " << i << ": " << FrameStatusName((*frames)[i].status);
    ++fitted;
    const Pose2d p = RelabelSidesForYaw((*frames)[i].pose, t.orientation, t.params.torso_yaw_deg());
    const double height_px = t.scale * body_height_m_;
    for (int j = 0; j < kNumJoints; ++j) {
      ++candidates;
      bool visible = true;
      for (int k = 0; k < kNumSegments; ++k) {
        const Segment seg = SegmentAt(k);
        const bool touches = Index(ProximalJoint(seg)) == j || Index(DistalJoint(seg)) == j;
        if (touches && t.segments[k].visible_fraction < 0.8) visible = false;
      }
      if (visible) errors.push_back(glm::length(p.joints_px[j] - t.joints2d[j]) / height_px);
    }
  }
  const int unoccluded = static_cast<int>(errors.size());
  // Enough joints are visible for the median to mean something (the upper arm hanging against
  // the torso hides the shoulder and elbow on most frames of this profile walk).
  ASSERT_GT(unoccluded, candidates / 3) << unoccluded << " of " << candidates;
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  const double median = errors[errors.size() / 2];
  std::printf(
      "e2e: %d visible joints of %d on %d fitted frames, median 2D joint error %.2f%% of height\n",
      unoccluded,
      candidates,
      fitted,
      100.0 * median);
  EXPECT_LT(median, 0.05);

  // The 3D pass with the true orientation and directions on every 5th frame.
  UserInputs inputs;
  for (size_t i = 0; i < truth->size(); i += 5) {
    KeyframeInput k;
    k.frame = static_cast<int>(i);
    k.orientation = (*truth)[i].orientation;
    for (int s = 1; s < kNumSegments; ++s) {
      k.direction[s] = (*truth)[i].segments[s].nearer_end == NearerEnd::kDistal
                           ? DepthDirection::kToward
                           : DepthDirection::kAway;
    }
    inputs.Add(k);
  }
  const std::vector<int> keys = SelectKeyframes(*frames, KeyframeOptions{});
  StatusOr<std::vector<SolvedFrame>> solved = Lift3dSequence(*frames, keys, inputs, options);
  ASSERT_TRUE(solved.ok()) << solved.status().message();
  ASSERT_EQ(solved->size(), frames->size());
  std::vector<double> errors3d;
  for (int k : keys) {
    EXPECT_TRUE((*solved)[k].keyframe);
    if ((*solved)[k].status != FrameStatus::kOk) continue;
    const FrameTruth& t = (*truth)[k];
    const glm::dvec3 pa = (*solved)[k].joints3d[Index(Joint::kPelvis)];
    const glm::dvec3 pb = t.joints3d[Index(Joint::kPelvis)];
    for (int j = 0; j < kNumJoints; ++j) {
      errors3d.push_back(glm::length(((*solved)[k].joints3d[j] - pa) - (t.joints3d[j] - pb)));
    }
  }
  ASSERT_FALSE(errors3d.empty());
  std::nth_element(errors3d.begin(), errors3d.begin() + errors3d.size() / 2, errors3d.end());
  const double median3d = errors3d[errors3d.size() / 2];
  std::printf(
      "e2e: %zu key frames, median pelvis-relative 3D joint error %.3f m\n", keys.size(), median3d);
  // With the true orientation and every direction, what is left is the 2D fit's error lifted:
  // the median joint within 8% of the body's height (a limb lifted to the wrong depth side puts
  // its end a limb's length, 15-30% of the height, off). The figure measured is in
  // docs/decisions.md.
  EXPECT_LT(median3d, 0.08 * body_height_m_);
  const fs::path out = kTmp / "api_out";
  ASSERT_TRUE(WriteSolveOutputs(**source, *frames, *solved, options, 25.0, out.string()).ok());
  StatusOr<std::vector<SolvedFrame>> back = ReadPosesFile((out / "poses.jsonl").string());
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->size(), frames->size());
  EXPECT_TRUE(fs::exists(out / "motion.bvh"));
  EXPECT_TRUE(fs::exists(out / "contact_sheet.png"));
  EXPECT_TRUE(fs::exists(out / "overlays" / "000039.png"));
}

// The solve command's tracked 2D pass (solver/pipeline/tracked_solve.h) on a one-person render
// follows the walker on the frames the single-component pass fits, with the same silhouettes and
// fits where the walker is one component.
TEST_F(SolveEndToEnd, TrackedPassFitsTheRenderedWalkerLikeTheSingleComponentPass) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  SolverOptions options;
  options.background.warmup_frames = 40;
  // The same background as the single-component pass: without the outline ghost test, which
  // repairs the tracked pass's background under the ghost beside the walker's first position
  // (TrackedPassRepairsTheBackgroundUnderTheGhost below).
  options.tracking.ghost_edge_ratio = 0.0;
  auto source = FrameSource::Open((kTmp / "render" / "frames").string());
  ASSERT_TRUE(source.ok()) << source.status().message();
  const StatusOr<std::vector<Frame2d>> single = Solve2dSequence(**source, options);
  ASSERT_TRUE(single.ok()) << single.status().message();
  const StatusOr<TrackedSolve2d> tracked = SolveTracked2d(**source, options);
  ASSERT_TRUE(tracked.ok()) << tracked.status().message();
  ASSERT_EQ(tracked->performers.size(), 1u);
  EXPECT_EQ(tracked->switches, 0);
  const std::vector<Frame2d>& frames = tracked->performers[0].frames;
  ASSERT_EQ(frames.size(), single->size());
  int both = 0, single_ok = 0, same = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const Frame2d& a = (*single)[i];
    const Frame2d& b = frames[i];
    single_ok += a.status == FrameStatus::kOk ? 1 : 0;
    if (a.status != FrameStatus::kOk || b.status != FrameStatus::kOk) continue;
    ++both;
    // The tracked silhouette is the largest component plus the fragments the tracker joins to
    // it (solver/people/blob_tracker.h): a superset of the single-component one, equal where the
    // person is one component (all but a frame or two of the clothed render, where the trousers
    // and the shirt can part).
    EXPECT_LE(b.box.x, a.box.x) << i;
    EXPECT_GE(b.box.x + b.box.width, a.box.x + a.box.width) << i;
    EXPECT_GE(b.box.height, a.box.height) << i;
    EXPECT_GE(b.silhouette_area_px, a.silhouette_area_px) << i;
    if (a.silhouette_area_px == b.silhouette_area_px) {
      ++same;
      EXPECT_DOUBLE_EQ(a.pose.score, b.pose.score) << i;
    }
  }
  EXPECT_GE(both, single_ok - 1);
  EXPECT_GE(same, both - 2);
}

// The render's warm-up learns a patch beside the walker's first position (18x40 px at x = 170):
// a ghost, which the single-component pass keeps in its background and joins to the walker's
// silhouette where they touch. The tracked pass recognises it by its outline, absorbs it within
// a few frames, and its silhouette's box is then at least as close to the true one on every frame
// and closer on some.
TEST_F(SolveEndToEnd, TrackedPassRepairsTheBackgroundUnderTheGhost) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  SolverOptions options;
  options.background.warmup_frames = 40;
  auto source = FrameSource::Open((kTmp / "render" / "frames").string());
  ASSERT_TRUE(source.ok()) << source.status().message();
  const StatusOr<std::vector<Frame2d>> single = Solve2dSequence(**source, options);
  ASSERT_TRUE(single.ok()) << single.status().message();
  const StatusOr<TrackedSolve2d> tracked = SolveTracked2d(**source, options);
  ASSERT_TRUE(tracked.ok()) << tracked.status().message();
  int ghosts = 0;
  for (const TrackSummary& t : tracked->tracks) ghosts += t.ghost && t.last_frame <= 4 ? 1 : 0;
  EXPECT_EQ(ghosts, 1);
  const std::vector<Frame2d>& frames = tracked->performers.at(0).frames;
  int closer = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const Frame2d& a = (*single)[i];
    const Frame2d& b = frames[i];
    ASSERT_EQ(b.status, FrameStatus::kOk) << i;
    if (a.status != FrameStatus::kOk) continue;
    const ImageGray8 mask =
        ReadImageGray((kTmp / "render" / "masks" / fmt::format("{:06d}.png", i)).string()).value();
    int x0 = mask.width, x1 = -1;
    for (int y = 0; y < mask.height; ++y) {
      for (int x = 0; x < mask.width; ++x) {
        if (mask.at(x, y) == 0) continue;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
      }
    }
    const auto error = [&](const BoundingBox& box) {
      return std::abs(box.x - x0) + std::abs(box.x + box.width - 1 - x1);
    };
    EXPECT_LE(error(b.box), error(a.box) + 1) << "frame " << i;
    closer += error(b.box) + 1 < error(a.box) ? 1 : 0;
  }
  EXPECT_GE(closer, 1);
}

TEST_F(SolveEndToEnd, CliWritesOutputsAndResolvedOptions) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  const fs::path out = kTmp / "cli_out";
  std::string log;
  const int rc =
      RunCli("solve " + (kTmp / "render" / "frames").string() + " --out " + out.string() +
                 " --keyframes every:4 --set background.warmup_frames=40 --no-overlays",
             &log);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_TRUE(fs::exists(out / "poses.jsonl"));
  EXPECT_TRUE(fs::exists(out / "motion.bvh"));
  EXPECT_FALSE(fs::exists(out / "overlays"));
  StatusOr<std::string> json = ReadFileToString((out / "solve.json").string());
  ASSERT_TRUE(json.ok());
  EXPECT_NE(json->find("\"keyframes\": \"every:4\""), std::string::npos) << *json;
  EXPECT_NE(json->find("git_revision"), std::string::npos);
}

TEST_F(SolveEndToEnd, CliErrorsNameTheInputAndExitNonZero) {
  std::string log;
  fs::create_directories(kTmp);
  EXPECT_NE(RunCli("solve /nonexistent/clip.avi --out " + (kTmp / "x").string(), &log), 0);
  EXPECT_NE(log.find("silmocap solve: "), std::string::npos) << log;
  EXPECT_NE(log.find("/nonexistent/clip.avi"), std::string::npos) << log;

  const fs::path bad_inputs = kTmp / "bad_inputs.yaml";
  std::ofstream(bad_inputs) << "keyframes:\n  - frame: 0\n    orientation: sideways\n";
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  EXPECT_NE(RunCli("solve " + (kTmp / "render" / "frames").string() + " --out " +
                       (kTmp / "y").string() + " --inputs " + bad_inputs.string(),
                   &log),
            0);
  EXPECT_NE(log.find(bad_inputs.string() + ":3"), std::string::npos) << log;

  // An inputs file naming a frame the input does not have (the render has 40 frames).
  const fs::path far_inputs = kTmp / "far_inputs.yaml";
  std::ofstream(far_inputs) << "keyframes:\n  - frame: 500\n    orientation: left\n";
  EXPECT_NE(
      RunCli("solve " + (kTmp / "render" / "frames").string() + " --out " + (kTmp / "w").string() +
                 " --inputs " + far_inputs.string() + " --no-overlays",
             &log),
      0);
  EXPECT_NE(log.find("frame 500 is outside the input"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(kTmp / "w" / "poses.jsonl"));

  EXPECT_NE(RunCli("solve " + (kTmp / "render" / "frames").string() + " --out " +
                       (kTmp / "z").string() + " --set fit2d.angle_divisions=abc",
                   &log),
            0);
  EXPECT_NE(log.find("solver.fit2d.angle_divisions = abc: expected an integer"), std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(kTmp / "z" / "poses.jsonl"));
}

// The render's true 2D joints as a detector's file: COCO results (image_id = frame, the face
// points at the head top) or an OpenPose list of frames (COCO-18), the arms' labels exchanged on
// the frames of `mirrored` (a detector mirroring a body that faces away), `frames` frames.
enum class KeypointFile { kCoco, kOpenPose };
std::string KeypointsOfTruth(const std::vector<FrameTruth>& truth,
                             KeypointFile kind,
                             int frames,
                             const std::vector<bool>& mirrored) {
  using J = Joint;
  const std::vector<J> coco17 = {J::kHeadTop,
                                 J::kHeadTop,
                                 J::kHeadTop,
                                 J::kHeadTop,
                                 J::kHeadTop,
                                 J::kLeftShoulder,
                                 J::kRightShoulder,
                                 J::kLeftElbow,
                                 J::kRightElbow,
                                 J::kLeftWrist,
                                 J::kRightWrist,
                                 J::kLeftHip,
                                 J::kRightHip,
                                 J::kLeftKnee,
                                 J::kRightKnee,
                                 J::kLeftAnkle,
                                 J::kRightAnkle};
  const std::vector<J> coco18 = {J::kHeadTop,
                                 J::kNeck,
                                 J::kRightShoulder,
                                 J::kRightElbow,
                                 J::kRightWrist,
                                 J::kLeftShoulder,
                                 J::kLeftElbow,
                                 J::kLeftWrist,
                                 J::kRightHip,
                                 J::kRightKnee,
                                 J::kRightAnkle,
                                 J::kLeftHip,
                                 J::kLeftKnee,
                                 J::kLeftAnkle,
                                 J::kHeadTop,
                                 J::kHeadTop,
                                 J::kHeadTop,
                                 J::kHeadTop};
  nlohmann::json out = nlohmann::json::array();
  for (int t = 0; t < frames; ++t) {
    std::array<glm::dvec2, kNumJoints> joints = truth[t % truth.size()].joints2d;
    if (t < static_cast<int>(mirrored.size()) && mirrored[t]) SwapSides(kArms, &joints);
    nlohmann::json values = nlohmann::json::array();
    for (J j : kind == KeypointFile::kCoco ? coco17 : coco18) {
      values.push_back(joints[Index(j)].x);
      values.push_back(joints[Index(j)].y);
      values.push_back(0.9);
    }
    if (kind == KeypointFile::kCoco) {
      out.push_back({{"image_id", t}, {"category_id", 1}, {"keypoints", values}, {"score", 0.9}});
    } else {
      out.push_back({{"people", {{{"pose_keypoints_2d", values}}}}});
    }
  }
  return out.dump(1);
}

TEST_F(SolveEndToEnd, CliUsesKeypointsAsACueWhoseSidesTheSolverDecides) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  StatusOr<std::vector<FrameTruth>> truth =
      ReadTruthFile((kTmp / "render" / "truth.jsonl").string());
  ASSERT_TRUE(truth.ok()) << truth.status().message();
  const int n = static_cast<int>(truth->size());
  // The same true points, labelled as the truth says and labelled the other way round on every
  // frame: the solver pairs a cue limb with its own limb by position, so both solves must be the
  // same bytes, and the second's disagreements the first's complement.
  std::map<std::string, nlohmann::json> cues;
  std::map<std::string, std::string> poses;
  for (const bool mirror : {false, true}) {
    const std::string name = mirror ? "mirrored" : "true";
    const fs::path file = kTmp / ("coco_" + name + ".json");
    std::ofstream(file) << KeypointsOfTruth(
        *truth, KeypointFile::kCoco, n, std::vector<bool>(n, mirror));
    const fs::path out = kTmp / ("kp_" + name);
    std::string log;
    ASSERT_EQ(RunCli("solve " + (kTmp / "render" / "frames").string() + " --out " + out.string() +
                         " --keypoints " + file.string() +
                         " --set background.warmup_frames=40 --no-overlays",
                     &log),
              0)
        << log;
    StatusOr<std::string> json = ReadFileToString((out / "solve.json").string());
    ASSERT_TRUE(json.ok());
    const nlohmann::json j = nlohmann::json::parse(*json);
    ASSERT_TRUE(j.contains("joint_cues")) << *json;
    // The keypoints' entry, beside the part network's (on by default: its peaks are a cue too).
    ASSERT_EQ(j["joint_cues"].size(), 2u) << *json;
    for (const nlohmann::json& c : j["joint_cues"]) {
      if (c["source"] == "keypoints") cues[name] = c;
    }
    ASSERT_TRUE(cues.count(name)) << *json;
    StatusOr<std::string> p = ReadFileToString((out / "poses.jsonl").string());
    ASSERT_TRUE(p.ok());
    poses[name] = *p;
  }
  EXPECT_EQ(cues["true"]["source"], "keypoints");
  EXPECT_EQ(cues["true"]["frames_with_cues"].get<int>(), n);
  const int arm_frames = cues["true"]["arm_frames"].get<int>();
  EXPECT_EQ(arm_frames, n);
  EXPECT_EQ(cues["true"]["arm_side_disagreements"].get<int>() +
                cues["mirrored"]["arm_side_disagreements"].get<int>(),
            arm_frames);
  EXPECT_EQ(cues["true"]["leg_side_disagreements"], cues["mirrored"]["leg_side_disagreements"]);
  EXPECT_TRUE(poses["true"] == poses["mirrored"]) << "the cue's labels changed the solve";

  // An OpenPose file (COCO-18 layout, a list of frames) is read the same way.
  const fs::path openpose = kTmp / "openpose.json";
  std::ofstream(openpose) << KeypointsOfTruth(*truth, KeypointFile::kOpenPose, n, {});
  std::string log;
  ASSERT_EQ(RunCli("solve " + (kTmp / "render" / "frames").string() + " --out " +
                       (kTmp / "kp_openpose").string() + " --keypoints " + openpose.string() +
                       " --set background.warmup_frames=40 --no-overlays",
                   &log),
            0)
      << log;
  StatusOr<std::string> json = ReadFileToString((kTmp / "kp_openpose" / "solve.json").string());
  ASSERT_TRUE(json.ok());
  EXPECT_EQ(nlohmann::json::parse(*json)["joint_cues"][0]["frames_with_cues"].get<int>(), n);
}

TEST_F(SolveEndToEnd, CliKeypointErrorsNameTheFileAndWriteNothing) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  StatusOr<std::vector<FrameTruth>> truth =
      ReadTruthFile((kTmp / "render" / "truth.jsonl").string());
  ASSERT_TRUE(truth.ok()) << truth.status().message();
  const int n = static_cast<int>(truth->size());
  const std::string frames = (kTmp / "render" / "frames").string();
  struct Case {
    std::string what, file, text, message;
  };
  const std::vector<Case> cases = {
      {"malformed JSON",
       "broken.json",
       "[\n {\"image_id\": 0,,\n",
       "broken.json:2: malformed JSON"},
      {"an OpenPose list one frame short",
       "short.json",
       KeypointsOfTruth(*truth, KeypointFile::kOpenPose, n - 1, {}),
       fmt::format("short.json: {} frames, expected {}", n - 1, n)},
      {"a MediaPipe file of another clip",
       "mediapipe.json",
       R"({"format": "silmocap.mediapipe_pose", "version": 1, "image_width": 320,)"
       R"( "image_height": 240, "frame_count": 1, "frames": [{"frame": 0,)"
       R"( "image_landmarks": null, "world_landmarks": null}]})",
       fmt::format("mediapipe.json: 1 frames, expected {}", n)},
      {"a COCO result beyond the clip",
       "coco_far.json",
       std::string(R"([{"image_id": 500, "category_id": 1, "keypoints": [)") +
           [] {
             std::string v;
             for (int i = 0; i < 17; ++i) v += std::string(i ? "," : "") + "10,10,0.9";
             return v;
           }() +
           "]}]",
       "coco_far.json"},
  };
  for (const Case& c : cases) {
    const fs::path file = kTmp / c.file;
    std::ofstream(file) << c.text;
    const fs::path out = kTmp / ("kp_bad_" + c.file);
    std::string log;
    EXPECT_NE(RunCli("solve " + frames + " --out " + out.string() + " --keypoints " +
                         file.string() + " --set background.warmup_frames=40 --no-overlays",
                     &log),
              0)
        << c.what;
    EXPECT_NE(log.find("--keypoints"), std::string::npos) << c.what << ": " << log;
    EXPECT_NE(log.find(c.message), std::string::npos) << c.what << ": " << log;
    EXPECT_FALSE(fs::exists(out / "poses.jsonl")) << c.what;
  }
  // The cue is the sequence solver's: with the paper's preset it is an error, not ignored.
  const fs::path good = kTmp / "good.json";
  std::ofstream(good) << KeypointsOfTruth(*truth, KeypointFile::kCoco, n, {});
  std::string log;
  EXPECT_NE(RunCli("solve " + frames + " --out " + (kTmp / "kp_paper").string() + " --keypoints " +
                       good.string() + " --preset paper --no-overlays",
                   &log),
            0);
  EXPECT_NE(log.find("--preset paper"), std::string::npos) << log;
}

TEST_F(SolveEndToEnd, CliMissingPartModelIsAnErrorNamingIt) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  const fs::path out = kTmp / "parts_missing";
  std::string log;
  EXPECT_NE(RunCli("solve " + (kTmp / "render" / "frames").string() + " --out " + out.string() +
                       " --set solver.sequence.part_evidence=/nonexistent/parts.onnx --no-overlays",
                   &log),
            0);
  EXPECT_NE(log.find("solver.sequence.part_evidence"), std::string::npos) << log;
  EXPECT_NE(log.find("/nonexistent/parts"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "poses.jsonl"));
}

TEST_F(SolveEndToEnd, CliMakesFramesWithUserJointsKeyFrames) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  fs::create_directories(kTmp);
  const fs::path inputs = kTmp / "joint_inputs.yaml";
  std::ofstream(inputs) << "keyframes:\n  - frame: 7\n    joints: {left_wrist: [100, 120]}\n";
  const fs::path out = kTmp / "joints_out";
  std::string log;
  ASSERT_EQ(RunCli("solve " + (kTmp / "render" / "frames").string() + " --out " + out.string() +
                       " --keyframes every:10 --no-overlays --inputs " + inputs.string(),
                   &log),
            0)
      << log;
  StatusOr<std::vector<SolvedFrame>> poses = ReadPosesFile((out / "poses.jsonl").string());
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  ASSERT_GT(poses->size(), 10u);
  EXPECT_TRUE((*poses)[7].keyframe);  // not on the every:10 grid: added for the user's joint
  EXPECT_FALSE((*poses)[6].keyframe);
  // The clip refinement (solver.refine, on) solves the frame with the click as a strong 2D point
  // residual: the refined pose's wrist lands within 1 px of it, and the frame is marked.
  const glm::dvec2 wrist = (*poses)[7].joints2d[Index(Joint::kLeftWrist)];
  EXPECT_LT(glm::length(wrist - glm::dvec2(100.0, 120.0)), 1.0) << wrist.x << "," << wrist.y;
  EXPECT_TRUE((*poses)[7].refined);
}

// poses.jsonl without the per-frame solver time (not part of determinism checks).
std::string PosesWithoutTimes(const fs::path& file) {
  std::ifstream in(file);
  std::string line, out;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase("time_ms");
    out += j.dump() + "\n";
  }
  return out;
}

std::string FileText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST_F(SolveEndToEnd, PresetPaperIsTheSequenceSolverSwitchedOff) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  const std::string frames = (kTmp / "render" / "frames").string();
  std::string log;
  ASSERT_EQ(RunCli("solve " + frames + " --out " + (kTmp / "preset").string() +
                       " --no-overlays --preset paper",
                   &log),
            0)
      << log;
  ASSERT_EQ(RunCli("solve " + frames + " --out " + (kTmp / "disabled").string() +
                       " --no-overlays --set sequence.enabled=false",
                   &log),
            0)
      << log;
  ASSERT_EQ(
      RunCli("solve " + frames + " --out " + (kTmp / "sequence").string() + " --no-overlays", &log),
      0)
      << log;
  const std::string preset = PosesWithoutTimes(kTmp / "preset" / "poses.jsonl");
  ASSERT_FALSE(preset.empty());
  EXPECT_EQ(preset, PosesWithoutTimes(kTmp / "disabled" / "poses.jsonl"));
  EXPECT_EQ(FileText(kTmp / "preset" / "motion.bvh"), FileText(kTmp / "disabled" / "motion.bvh"));
  // The paper's pipeline interpolates between key frames; the sequence solver lifts every frame.
  StatusOr<std::vector<SolvedFrame>> paper =
      ReadPosesFile((kTmp / "preset" / "poses.jsonl").string());
  StatusOr<std::vector<SolvedFrame>> seq =
      ReadPosesFile((kTmp / "sequence" / "poses.jsonl").string());
  ASSERT_TRUE(paper.ok() && seq.ok());
  int interpolated = 0, seq_interpolated = 0;
  for (const SolvedFrame& f : *paper) interpolated += f.status == FrameStatus::kInterpolated;
  for (const SolvedFrame& f : *seq) seq_interpolated += f.status == FrameStatus::kInterpolated;
  EXPECT_GT(interpolated, 0);
  EXPECT_EQ(seq_interpolated, 0);
  const nlohmann::json a = nlohmann::json::parse(FileText(kTmp / "preset" / "solve.json"));
  const nlohmann::json b = nlohmann::json::parse(FileText(kTmp / "sequence" / "solve.json"));
  EXPECT_EQ(a["solver"], "paper");
  EXPECT_EQ(b["solver"], "sequence");
  EXPECT_NE(
      RunCli("solve " + frames + " --out " + (kTmp / "bad_preset").string() + " --preset fancy",
             &log),
      0);
  EXPECT_NE(log.find("--preset fancy"), std::string::npos) << log;
}

TEST_F(SolveEndToEnd, InputsForMissingFramesOrUnknownSegmentsNameTheFileAndFrame) {
  ASSERT_TRUE(render_status_.ok()) << render_status_.message();
  const std::string frames = (kTmp / "render" / "frames").string();
  struct Case {
    const char* name;
    const char* yaml;
    const char* expect;
  };
  const Case cases[] = {
      {"orientation", "keyframes:\n  - frame: 999\n    orientation: left\n", "frame 999"},
      {"direction",
       "keyframes:\n  - frame: 500\n    directions: {left_upper_arm: toward}\n",
       "frame 500"},
      {"segment",
       "keyframes:\n  - frame: 3\n    directions: {left_elbow_thing: toward}\n",
       "left_elbow_thing"},
  };
  for (const Case& c : cases) {
    const fs::path file = kTmp / (std::string("bad_") + c.name + ".yaml");
    std::ofstream(file) << c.yaml;
    const fs::path out = kTmp / (std::string("bad_out_") + c.name);
    std::string log;
    EXPECT_NE(RunCli("solve " + frames + " --out " + out.string() + " --no-overlays --inputs " +
                         file.string(),
                     &log),
              0)
        << c.name;
    EXPECT_NE(log.find(file.string()), std::string::npos) << c.name << ": " << log;
    EXPECT_NE(log.find(c.expect), std::string::npos) << c.name << ": " << log;
    EXPECT_FALSE(fs::exists(out / "poses.jsonl")) << c.name;
    EXPECT_FALSE(fs::exists(out / "tracks.jsonl")) << c.name;
  }
}

}  // namespace
}  // namespace silmocap
