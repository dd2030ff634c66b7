#include "synth/motion_source.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/bvh.h"
#include "core/file_io.h"
#include "core/frame_records.h"
#include "synth/joint_map.h"

namespace silmocap {
namespace {

const std::string kDir = std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/";
const std::string kWalk = kDir + "131_01.bvh";
const std::string kSalsa = kDir + "60_01_scaled.bvh";

MotionOptions Options(const std::string& path, double fps = 0.0) {
  MotionOptions o;
  o.path = path;
  o.fps = fps;
  return o;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  std::string path = std::string(SILMOCAP_BINARY_DIR) + "/motion_source_test_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(LoadMotionClip, CmuWalkAt25FpsKeepsSegmentLengthsAndAlternatesLegs) {
  const BodyDimensions body = Table1Body();
  const StatusOr<MotionClip> clip = LoadMotionClip(Options(kWalk, 25.0), body);
  ASSERT_TRUE(clip.ok()) << clip.status().message();
  EXPECT_EQ(clip->joint_map_used, "cmu");
  ASSERT_GT(clip->poses.size(), 100u);

  // Walking direction: horizontal pelvis displacement over the clip.
  glm::dvec3 walk = clip->poses.back().pelvis - clip->poses.front().pelvis;
  walk.y = 0.0;
  ASSERT_GT(glm::length(walk), 1.0) << "the clip should travel more than a metre";
  walk = glm::normalize(walk);

  int swaps = 0, last_sign = 0;
  double mean_facing = 0.0;
  for (const SkeletonPose& pose : clip->poses) {
    // The performer faces where they walk (left x up = front, core/pose.h): a left/right mix-up
    // in the map or the torso_left construction would make this negative.
    mean_facing +=
        glm::dot(glm::cross(pose.torso_left, pose.direction[Index(Segment::kTorso)]), walk) /
        static_cast<double>(clip->poses.size());
    const auto j = ForwardKinematics(pose, body);
    for (int s = 0; s < kNumSegments; ++s) {
      const Segment seg = SegmentAt(s);
      ASSERT_NEAR(glm::length(j[Index(DistalJoint(seg))] - j[Index(ProximalJoint(seg))]),
                  body.length(seg),
                  1e-9);
    }
    // torso_left is a unit vector across the torso.
    EXPECT_NEAR(glm::length(pose.torso_left), 1.0, 1e-9);
    EXPECT_NEAR(glm::dot(pose.torso_left, pose.direction[Index(Segment::kTorso)]), 0.0, 1e-9);
    // The body is upright while walking.
    EXPECT_GT(pose.direction[Index(Segment::kTorso)].y, 0.8);
    const double ahead = glm::dot(j[Index(Joint::kLeftAnkle)] - j[Index(Joint::kRightAnkle)], walk);
    if (std::abs(ahead) < 0.1) continue;  // feet side by side: no order
    const int sign = ahead > 0 ? 1 : -1;
    if (last_sign != 0 && sign != last_sign) ++swaps;
    last_sign = sign;
  }
  EXPECT_GE(swaps, 4) << "the legs should alternate in a walk";
  EXPECT_GT(mean_facing, 0.5);
  // Pelvis height: roughly the model's leg length above the ankles.
  const auto j0 = ForwardKinematics(clip->poses[clip->poses.size() / 2], body);
  const double pelvis_above_ankles =
      j0[Index(Joint::kPelvis)].y -
      std::min(j0[Index(Joint::kLeftAnkle)].y, j0[Index(Joint::kRightAnkle)].y);
  EXPECT_GT(pelvis_above_ankles,
            0.8 * (body.length(Segment::kLeftUpperLeg) + body.length(Segment::kLeftLowerLeg)));
}

TEST(LoadMotionClip, ResamplingGivesExpectedFrameCountAndTimes) {
  const BvhClip bvh = ReadBvh(kWalk).value();
  const double duration = (bvh.num_frames - 1) * bvh.frame_time_s;
  for (double fps : {25.0, 30.0, 7.5}) {
    const StatusOr<MotionClip> clip = LoadMotionClip(Options(kWalk, fps), Table1Body());
    ASSERT_TRUE(clip.ok()) << clip.status().message();
    // Times k / fps while inside the clip.
    const size_t expected = static_cast<size_t>(std::floor(duration * fps + 1e-6)) + 1;
    ASSERT_EQ(clip->poses.size(), expected) << fps;
    ASSERT_EQ(clip->source_time_s.size(), expected);
    for (size_t k = 0; k < expected; ++k) EXPECT_DOUBLE_EQ(clip->source_time_s[k], k / fps);
    EXPECT_LE(clip->source_time_s.back(), duration + 1e-9);
    EXPECT_GT(clip->source_time_s.back() + 1.0 / fps, duration);
    EXPECT_DOUBLE_EQ(clip->fps, fps);
    EXPECT_EQ(clip->source_frames, bvh.num_frames);
  }
  // Without fps: the clip's own frames.
  const StatusOr<MotionClip> own = LoadMotionClip(Options(kWalk), Table1Body());
  ASSERT_TRUE(own.ok());
  EXPECT_EQ(own->poses.size(), static_cast<size_t>(bvh.num_frames));
  EXPECT_NEAR(own->fps, 1.0 / bvh.frame_time_s, 1e-9);
}

TEST(LoadMotionClip, ResampledFramesInterpolateTheirNeighbours) {
  // At twice the source rate every odd frame lies (almost exactly) halfway between two source
  // frames, so its joints are close to the mean of the neighbouring even frames, and every even
  // frame is (almost) a source frame.
  const BvhClip bvh = ReadBvh(kWalk).value();
  const BodyDimensions body = Table1Body();
  MotionOptions o = Options(kWalk, 2.0 / bvh.frame_time_s);
  o.start = 200;
  o.end = 260;
  const MotionClip twice = LoadMotionClip(o, body).value();
  MotionOptions own_options = Options(kWalk);
  own_options.start = 100;
  own_options.end = 130;
  const MotionClip own = LoadMotionClip(own_options, body).value();
  for (size_t k = 0; k + 2 < twice.poses.size(); k += 2) {
    const auto a = ForwardKinematics(twice.poses[k], body);
    const auto mid = ForwardKinematics(twice.poses[k + 1], body);
    const auto b = ForwardKinematics(twice.poses[k + 2], body);
    const auto src = ForwardKinematics(own.poses[k / 2], body);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_LT(glm::length(mid[j] - 0.5 * (a[j] + b[j])), 0.01) << "frame " << k + 1;
      EXPECT_LT(glm::length(a[j] - src[j]), 1e-3) << "frame " << k;
    }
  }
}

TEST(LoadMotionClip, FrameRangeAndStepCountAtTheResampledRate) {
  MotionOptions o = Options(kWalk, 25.0);
  o.start = 10;
  o.end = 50;
  o.step = 5;
  const StatusOr<MotionClip> clip = LoadMotionClip(o, Table1Body());
  ASSERT_TRUE(clip.ok()) << clip.status().message();
  ASSERT_EQ(clip->poses.size(), 8u);
  EXPECT_DOUBLE_EQ(clip->fps, 5.0);
  for (size_t i = 0; i < 8; ++i) EXPECT_DOUBLE_EQ(clip->source_time_s[i], (10.0 + 5.0 * i) / 25.0);
  // The same frames as the whole resampled clip's.
  const MotionClip all = LoadMotionClip(Options(kWalk, 25.0), Table1Body()).value();
  EXPECT_EQ(clip->poses[3].pelvis, all.poses[25].pelvis);
  EXPECT_EQ(clip->poses[3].direction, all.poses[25].direction);
}

TEST(LoadMotionClip, SalsaLoadsWithSecondLifeMap) {
  const BodyDimensions body = Table1Body(1.6);
  MotionOptions o = Options(kSalsa, 25.0);
  const StatusOr<MotionClip> autod = LoadMotionClip(o, body);
  ASSERT_TRUE(autod.ok()) << autod.status().message();
  EXPECT_EQ(autod->joint_map_used, "secondlife");
  o.joint_map = "secondlife";
  const StatusOr<MotionClip> clip = LoadMotionClip(o, body);
  ASSERT_TRUE(clip.ok()) << clip.status().message();
  ASSERT_GT(clip->poses.size(), 100u);
  EXPECT_EQ(clip->poses.size(), autod->poses.size());
  for (size_t f = 0; f < clip->poses.size(); f += 25) {
    const SkeletonPose& p = clip->poses[f];
    EXPECT_GT(p.direction[Index(Segment::kTorso)].y, 0.5) << f;  // a dancer stays upright
    EXPECT_GT(p.direction[Index(Segment::kHead)].y, 0.0) << f;
    const auto j = ForwardKinematics(p, body);
    // Legs under the body (the dancer dips deeply around 7 s, so only the order is checked
    // here; the standing height at the start is checked below).
    const double lower_ankle =
        std::min(j[Index(Joint::kLeftAnkle)].y, j[Index(Joint::kRightAnkle)].y);
    EXPECT_GT(j[Index(Joint::kPelvis)].y, lower_ankle) << f;
    EXPECT_GT(j[Index(Joint::kHeadTop)].y, j[Index(Joint::kNeck)].y) << f;
  }
  // Standing at the start: the pelvis is about a leg length above the lower ankle (the scale
  // from source to model units makes the source's legs the model's).
  const auto j0 = ForwardKinematics(clip->poses[0], body);
  const double leg = body.length(Segment::kLeftUpperLeg) + body.length(Segment::kLeftLowerLeg);
  const double lower0 = std::min(j0[Index(Joint::kLeftAnkle)].y, j0[Index(Joint::kRightAnkle)].y);
  EXPECT_NEAR(clip->poses[0].pelvis.y - lower0, leg, 0.1 * leg);
  // The CMU map does not fit this skeleton.
  o.joint_map = "cmu";
  const StatusOr<MotionClip> wrong = LoadMotionClip(o, body);
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.status().code(), StatusCode::kNotFound);
  EXPECT_NE(wrong.status().message().find("'Head'"), std::string::npos) << wrong.status().message();
}

TEST(LoadMotionClip, MappingFileEqualsBuiltInMap) {
  MotionOptions o = Options(kWalk, 25.0);
  o.end = 40;
  o.joint_map = "cmu";
  const MotionClip builtin = LoadMotionClip(o, Table1Body()).value();
  o.joint_map = kDir + "maps/cmu.yaml";
  const StatusOr<MotionClip> file = LoadMotionClip(o, Table1Body());
  ASSERT_TRUE(file.ok()) << file.status().message();
  EXPECT_EQ(file->joint_map_used, o.joint_map);
  ASSERT_EQ(file->poses.size(), builtin.poses.size());
  for (size_t f = 0; f < file->poses.size(); ++f) {
    EXPECT_EQ(file->poses[f].direction, builtin.poses[f].direction);
    EXPECT_EQ(file->poses[f].pelvis, builtin.poses[f].pelvis);
  }
  // A map with its own pelvis and neck choices gives a different but valid motion.
  o.joint_map = kDir + "maps/cmu_root_pelvis.yaml";
  const StatusOr<MotionClip> custom = LoadMotionClip(o, Table1Body());
  ASSERT_TRUE(custom.ok()) << custom.status().message();
  EXPECT_NE(custom->poses[0].pelvis, builtin.poses[0].pelvis);
  o.joint_map = kDir + "maps/secondlife.yaml";
  o.path = kSalsa;
  EXPECT_TRUE(LoadMotionClip(o, Table1Body()).ok());
}

TEST(LoadMotionClip, BadMappingFilesNameFileLineAndKey) {
  const std::string good = ReadFileToString(kDir + "maps/cmu.yaml").value();
  MotionOptions o = Options(kWalk);
  o.end = 5;

  // Unknown key on line 2.
  o.joint_map = WriteTemp("unknown.yaml", "head_top: Head/end\nnose: Head\n");
  Status s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_NE(s.message().find(o.joint_map + ":2:"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("'nose'"), std::string::npos) << s.message();

  // Missing key.
  std::string missing = good;
  missing.erase(missing.find("left_knee: LeftKnee\n"), std::string("left_knee: LeftKnee\n").size());
  o.joint_map = WriteTemp("missing.yaml", missing);
  s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_NE(s.message().find("'left_knee'"), std::string::npos) << s.message();

  // A source joint absent from the clip: the error gives the mapping file's line.
  std::string absent = good;
  absent.replace(absent.find("LeftKnee"), 8, "LeftKneee");
  int line = 1;
  for (size_t i = 0; i < absent.find("LeftKneee"); ++i) line += absent[i] == '\n';
  o.joint_map = WriteTemp("absent.yaml", absent);
  s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_NE(s.message().find(o.joint_map + ":" + std::to_string(line) + ":"), std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("'LeftKneee'"), std::string::npos) << s.message();

  // YAML syntax error and a non-mapping document.
  o.joint_map = WriteTemp("syntax.yaml", "head_top: [Head\nneck: Neck\n");
  s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_EQ(s.message().rfind(o.joint_map + ":", 0), 0u) << s.message();
  o.joint_map = WriteTemp("list.yaml", "- Head\n- Neck\n");
  EXPECT_EQ(LoadMotionClip(o, Table1Body()).status().code(), StatusCode::kDataLoss);
  // A nested value where a joint name belongs.
  o.joint_map = WriteTemp("nested.yaml", "head_top:\n  joint: Head\n");
  s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_NE(s.message().find("head_top"), std::string::npos) << s.message();
}

TEST(LoadMotionClip, BadOptionsAndFiles) {
  MotionOptions o = Options(kDir + "no_such_clip.bvh");
  Status s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_NE(s.message().find("no_such_clip.bvh"), std::string::npos);

  o = Options(kWalk);
  o.joint_map = "cmuu";
  s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_NE(s.message().find("'cmuu'"), std::string::npos) << s.message();

  o = Options(kWalk, -25.0);
  s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("motion.fps = -25"), std::string::npos) << s.message();

  o = Options(kWalk, 1e6);
  EXPECT_EQ(LoadMotionClip(o, Table1Body()).status().code(), StatusCode::kInvalidArgument);

  o = Options(kWalk);
  o.step = 0;
  EXPECT_EQ(LoadMotionClip(o, Table1Body()).status().code(), StatusCode::kInvalidArgument);

  o = Options(kWalk, 25.0);
  o.start = 100;
  o.end = 5000;
  s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_EQ(s.code(), StatusCode::kOutOfRange);
  EXPECT_NE(s.message().find("100:5000"), std::string::npos) << s.message();
  o.start = 994;  // inside the clip at 120 fps, outside at 25 fps
  o.end = -1;
  EXPECT_EQ(LoadMotionClip(o, Table1Body()).status().code(), StatusCode::kOutOfRange);

  // A BVH whose skeleton matches no built-in map.
  o = Options(WriteTemp("foreign.bvh",
                        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition "
                        "Zposition\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\n"
                        "Frame Time: 0.1\n0 0 0\n"));
  s = LoadMotionClip(o, Table1Body()).status();
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_NE(s.message().find("auto"), std::string::npos) << s.message();
}

TEST(ParseFrameRange, AcceptsTheThreeForms) {
  int a = -5, b = -5, k = -5;
  ASSERT_TRUE(ParseFrameRange("10:92:1", &a, &b, &k).ok());
  EXPECT_EQ(a, 10);
  EXPECT_EQ(b, 92);
  EXPECT_EQ(k, 1);
  ASSERT_TRUE(ParseFrameRange("3:40:4", &a, &b, &k).ok());
  EXPECT_EQ(k, 4);
  ASSERT_TRUE(ParseFrameRange("0:7", &a, &b, &k).ok());
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, 7);
  EXPECT_EQ(k, 1);
  ASSERT_TRUE(ParseFrameRange("25:", &a, &b, &k).ok());
  EXPECT_EQ(a, 25);
  EXPECT_EQ(b, -1);
  ASSERT_TRUE(ParseFrameRange("25::2", &a, &b, &k).ok());
  EXPECT_EQ(b, -1);
  EXPECT_EQ(k, 2);
}

TEST(ParseFrameRange, ClearErrors) {
  int a = 0, b = 0, k = 0;
  auto message = [&](const std::string& text) {
    const Status s = ParseFrameRange(text, &a, &b, &k);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << text;
    return s.message();
  };
  EXPECT_EQ(message("10:x"), "frames '10:x': END must be an integer");
  EXPECT_EQ(message("y:10"), "frames 'y:10': START must be an integer");
  EXPECT_EQ(message(":10"), "frames ':10': START must be an integer");
  EXPECT_EQ(message("-1:10"), "frames '-1:10': START must be >= 0");
  EXPECT_EQ(message("10:5"), "frames '10:5': END must be > START (END is exclusive)");
  EXPECT_EQ(message("1:5:0"), "frames '1:5:0': STEP must be >= 1");
  EXPECT_EQ(message("1:5:z"), "frames '1:5:z': STEP must be an integer");
  EXPECT_EQ(message("1:5:2:3"), "frames '1:5:2:3': STEP must be an integer");
  EXPECT_NE(message("12").find("START:END"), std::string::npos);
  EXPECT_EQ(a, 0);  // outputs untouched on error
}

TEST(LoadMotionClip, Deterministic) {
  MotionOptions o = Options(kWalk, 25.0);
  o.end = 30;
  const MotionClip a = LoadMotionClip(o, Table1Body()).value();
  const MotionClip b = LoadMotionClip(o, Table1Body()).value();
  for (size_t f = 0; f < a.poses.size(); ++f) {
    EXPECT_EQ(a.poses[f].direction, b.poses[f].direction);
    EXPECT_EQ(a.poses[f].torso_left, b.poses[f].torso_left);
  }
}

}  // namespace
}  // namespace silmocap
