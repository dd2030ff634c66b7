#include "synth/joint_namings.h"

#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "core/bvh.h"
#include "core/file_io.h"
#include "core/frame_records.h"
#include "synth/joint_map.h"
#include "synth/motion_source.h"
#include "synth/t_pose.h"

namespace silmocap {
namespace {

const std::string kMocap = std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/";
const std::string kNamings = kMocap + "namings/";
// The naming clips hold source frames 0..23 of 131_01 (scripts/make_naming_clips.py); mobu and
// mixamo have a T-pose in front of them.
constexpr int kSourceFrames = 24;

std::string WriteTemp(const std::string& name, const std::string& text) {
  std::string path = std::string(SILMOCAP_BINARY_DIR) + "/joint_namings_test_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Replaces the joint name `from` (a whole word after ROOT / JOINT) by `to`.
std::string RenameJoint(const std::string& text, const std::string& from, const std::string& to) {
  return std::regex_replace(text, std::regex("(ROOT|JOINT) " + from + "(\\s)"), "$1 " + to + "$2");
}

MotionClip Load(const std::string& path, int start, int end, const std::string& map = "auto") {
  MotionOptions o;
  o.path = path;
  o.start = start;
  o.end = end;
  o.joint_map = map;
  StatusOr<MotionClip> clip = LoadMotionClip(o, Table1Body());
  EXPECT_TRUE(clip.ok()) << path << ": " << clip.status().message();
  return clip.ok() ? *clip : MotionClip{};
}

void ExpectSamePoses(const MotionClip& a, const MotionClip& b, const std::string& what) {
  ASSERT_EQ(a.poses.size(), b.poses.size()) << what;
  ASSERT_FALSE(a.poses.empty()) << what;
  for (size_t f = 0; f < a.poses.size(); ++f) {
    for (int s = 0; s < kNumSegments; ++s) {
      EXPECT_NEAR(glm::length(a.poses[f].direction[s] - b.poses[f].direction[s]), 0.0, 1e-12)
          << what << " frame " << f << " segment " << SegmentName(SegmentAt(s));
    }
    EXPECT_NEAR(glm::length(a.poses[f].torso_left - b.poses[f].torso_left), 0.0, 1e-12) << what;
    EXPECT_NEAR(glm::length(a.poses[f].pelvis - b.poses[f].pelvis), 0.0, 1e-12) << what;
  }
}

TEST(NormalizeJointName, IgnoresCaseAndSeparators) {
  EXPECT_EQ(NormalizeJointName("LeftUpLeg"), "leftupleg");
  EXPECT_EQ(NormalizeJointName("left_up-leg"), "leftupleg");
  EXPECT_EQ(NormalizeJointName("LEFT UP.LEG"), "leftupleg");
  EXPECT_EQ(NormalizeJointName("Bip01 L Thigh"), "bip01lthigh");
}

TEST(IgnoredJointPrefix, NamespacesAndSharedPrefixes) {
  auto prefix = [](const std::string& file) {
    return IgnoredJointPrefix(ReadBvh(kNamings + file).value());
  };
  EXPECT_EQ(prefix("131_01_mixamo.bvh"), "mixamorig:");
  EXPECT_EQ(prefix("131_01_biped.bvh"), "Bip01_");
  EXPECT_EQ(prefix("131_01_mobu.bvh"), "");
  EXPECT_EQ(IgnoredJointPrefix(ReadBvh(kMocap + "131_01.bvh").value()), "");
  // 3ds Max's own spelling: a root "Bip01" and children "Bip01 Pelvis", ...
  const std::string biped = ReadFileToString(kNamings + "131_01_biped.bvh").value();
  std::string spaced = std::regex_replace(biped, std::regex("Bip01_Pelvis"), "Bip01");
  spaced = std::regex_replace(spaced, std::regex("Bip01_"), "Bip01 ");
  spaced = std::regex_replace(spaced, std::regex("(Bip01 [LR])_"), "$1 ");
  const BvhClip clip = ParseBvh(spaced, "spaced.bvh").value();
  EXPECT_EQ(IgnoredJointPrefix(clip), "Bip01");
  ASSERT_TRUE(MatchNaming(*FindNaming("biped"), clip).complete());
}

TEST(JointMapAuto, EveryNamingClipRetargetsToTheSourcePoses) {
  const MotionClip source = Load(kMocap + "131_01.bvh", 0, kSourceFrames, "cmu");
  struct Case {
    const char* file;
    const char* naming;
    int first;  // first frame of the source motion (1 after a T-pose)
  };
  for (const Case& c : {Case{"131_01_mobu.bvh", "mobu", 1},
                        Case{"131_01_mixamo.bvh", "mobu", 1},
                        Case{"131_01_biovision.bvh", "biovision", 0},
                        Case{"131_01_asf.bvh", "asf", 0},
                        Case{"131_01_biped.bvh", "biped", 0},
                        Case{"131_01_unreal.bvh", "unreal", 0}}) {
    const MotionClip clip = Load(kNamings + c.file, c.first, c.first + kSourceFrames);
    EXPECT_EQ(clip.joint_map_used, c.naming) << c.file;
    ExpectSamePoses(clip, source, c.file);
    // The naming forced by name gives the same.
    ExpectSamePoses(Load(kNamings + c.file, c.first, c.first + kSourceFrames, c.naming),
                    source,
                    std::string(c.file) + " forced");
    // The chosen map is said, with every model joint's source.
    ASSERT_FALSE(clip.notes.empty()) << c.file;
    EXPECT_NE(clip.notes[0].find(std::string("joint map auto -> ") + c.naming), std::string::npos)
        << clip.notes[0];
    EXPECT_NE(clip.notes[0].find("left_knee="), std::string::npos) << clip.notes[0];
  }
  // The shipped clips keep their maps.
  EXPECT_EQ(Load(kMocap + "131_01.bvh", 0, 5).joint_map_used, "cmu");
  EXPECT_EQ(Load(kMocap + "60_01_scaled.bvh", 0, 5).joint_map_used, "secondlife");
}

TEST(JointMapAuto, MixamoNamespaceAndHeadTopJointAreUsed) {
  const MotionClip clip = Load(kNamings + "131_01_mixamo.bvh", 1, 3);
  ASSERT_FALSE(clip.notes.empty());
  EXPECT_NE(clip.notes[0].find("prefix 'mixamorig:' ignored"), std::string::npos) << clip.notes[0];
  EXPECT_NE(clip.notes[0].find("head_top=mixamorig:HeadTop_End "), std::string::npos)
      << clip.notes[0];
  EXPECT_NE(clip.notes[0].find("neck=mixamorig:Neck "), std::string::npos) << clip.notes[0];
}

TEST(JointMapAuto, CaseAndSeparatorsDoNotMatter) {
  const std::string mobu = ReadFileToString(kNamings + "131_01_mobu.bvh").value();
  const MotionClip reference = Load(kNamings + "131_01_mobu.bvh", 1, 9);
  std::string snake = mobu, upper = mobu;
  for (const char* side : {"Left", "Right"}) {
    const std::string s = side;
    const std::string lower = s == "Left" ? "left" : "right";
    const std::string caps = s == "Left" ? "LEFT" : "RIGHT";
    for (const char* part : {"UpLeg", "Leg", "Foot", "Arm", "ForeArm", "Hand"}) {
      std::string p = part, snake_part, caps_part;
      for (char ch : p) {
        if (std::isupper(static_cast<unsigned char>(ch))) snake_part += '_';
        snake_part += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        caps_part += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      }
      snake = RenameJoint(snake, s + p, lower + snake_part);      // left_up_leg
      upper = RenameJoint(upper, s + p, caps + "-" + caps_part);  // LEFT-UPLEG
    }
  }
  for (const auto& [name, text] : {std::pair{"snake.bvh", snake}, std::pair{"upper.bvh", upper}}) {
    ASSERT_NE(text, mobu);
    const MotionClip clip = Load(WriteTemp(name, text), 1, 9);
    EXPECT_EQ(clip.joint_map_used, "mobu") << name;
    ExpectSamePoses(clip, reference, name);
  }
}

TEST(JointMapAuto, NoFitNamesTheClosestNamingUnmatchedJointsAndNearNames) {
  const std::string mobu = ReadFileToString(kNamings + "131_01_mobu.bvh").value();
  const std::string path =
      WriteTemp("no_fit.bvh", RenameJoint(mobu, "LeftForeArm", "LeftFore_Arm2"));
  MotionOptions o;
  o.path = path;
  const Status s = LoadMotionClip(o, Table1Body()).status();
  ASSERT_EQ(s.code(), StatusCode::kNotFound) << s.message();
  const char* const kElbowMiss =
      "left_elbow (no joint 'LeftForeArm'; closest in the clip: 'LeftFore_Arm2'";
  for (const char* part : {"joint map 'auto'",
                           "closest is mobu",
                           "13 of 14 joints matched",
                           kElbowMiss,
                           "mapping file"}) {
    EXPECT_NE(s.message().find(part), std::string::npos) << part << "\n" << s.message();
  }
  EXPECT_EQ(s.message().find("right_elbow"), std::string::npos) << s.message();
  EXPECT_EQ(s.message().rfind(path + ":", 0), 0u) << s.message();
}

TEST(JointMapAuto, ForcedNamingThatDoesNotFitListsItsMisses) {
  MotionOptions o;
  o.path = kNamings + "131_01_unreal.bvh";
  o.joint_map = "cmu";
  const Status s = LoadMotionClip(o, Table1Body()).status();
  ASSERT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_NE(s.message().find("joint map 'cmu' does not fit"), std::string::npos) << s.message();
  // Only the head top matches (the head's End Site, through case folding).
  EXPECT_NE(s.message().find("1 of 14 joints matched"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("neck (no joint 'Neck'; closest in the clip: 'neck_01'"),
            std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("left_knee (no joint 'LeftKnee'"), std::string::npos) << s.message();
}

TEST(JointMapAuto, LimbsMustFollowTheHierarchy) {
  // Left and right knees swapped: the names all exist, but LeftLeg hangs below RightUpLeg.
  std::string mobu = ReadFileToString(kNamings + "131_01_mobu.bvh").value();
  mobu = RenameJoint(mobu, "LeftLeg", "TMP");
  mobu = RenameJoint(mobu, "RightLeg", "LeftLeg");
  mobu = RenameJoint(mobu, "TMP", "RightLeg");
  const BvhClip clip = ParseBvh(mobu, "swapped.bvh").value();
  const NamingMatch m = MatchNaming(*FindNaming("mobu"), clip);
  EXPECT_FALSE(m.complete());
  EXPECT_EQ(m.problem[Index(Joint::kLeftKnee)],
            "'LeftLeg' is not below 'LeftUpLeg' in the hierarchy");
  EXPECT_EQ(m.problem[Index(Joint::kRightKnee)],
            "'RightLeg' is not below 'RightUpLeg' in the hierarchy");
}

TEST(JointMapAuto, AmbiguousTolerantMatchIsReported) {
  std::string mobu = ReadFileToString(kNamings + "131_01_mobu.bvh").value();
  mobu = RenameJoint(mobu, "LeftFingerBase", "left_hand");  // as well as LeftHand
  mobu = RenameJoint(mobu, "LeftHand", "LEFTHAND");
  const BvhClip clip = ParseBvh(mobu, "ambiguous.bvh").value();
  const NamingMatch m = MatchNaming(*FindNaming("mobu"), clip);
  EXPECT_EQ(m.problem[Index(Joint::kLeftWrist)],
            "'LeftHand' is ambiguous ('LEFTHAND', 'left_hand')");
}

TEST(TPose, DetectedOnTheCalibrationFrameNotOnTheWalkNorArmsDown) {
  const BvhClip walk = ReadBvh(kMocap + "131_01.bvh").value();
  const ResolvedJointMap resolved =
      ResolveJointMap(SelectJointMap("cmu", walk, "131_01").value(), walk, "131_01").value();
  // The rest pose of this skeleton stands with the arms hanging and the legs apart.
  EXPECT_FALSE(
      IsTPose(MappedJointPositions(BvhForwardKinematics(walk, BvhRestPose(walk)), resolved)));
  for (int f = 0; f < walk.num_frames; f += 50) {
    EXPECT_FALSE(IsTPose(MappedJointPositions(BvhForwardKinematics(walk, f), resolved))) << f;
  }
  const BvhClip mobu = ReadBvh(kNamings + "131_01_mobu.bvh").value();
  const ResolvedJointMap mobu_map =
      ResolveJointMap(SelectJointMap("mobu", mobu, "mobu").value(), mobu, "mobu").value();
  EXPECT_TRUE(IsTPose(MappedJointPositions(BvhForwardKinematics(mobu, 0), mobu_map)));
  EXPECT_FALSE(IsTPose(MappedJointPositions(BvhForwardKinematics(mobu, 1), mobu_map)));
}

TEST(TPose, FirstFrameIsReportedAndKeptUnlessTheRangeSkipsIt) {
  const std::string mobu = kNamings + "131_01_mobu.bvh";
  const MotionClip all = Load(mobu, 0, -1);
  EXPECT_TRUE(all.first_frame_t_pose);
  EXPECT_EQ(all.poses.size(), kSourceFrames + 1u);  // kept
  ASSERT_EQ(all.notes.size(), 2u);
  EXPECT_NE(all.notes[1].find("frame 0 is a T-pose"), std::string::npos) << all.notes[1];
  EXPECT_NE(all.notes[1].find("--frames 1:"), std::string::npos) << all.notes[1];
  // Started after it: still flagged, no longer said.
  const MotionClip skipped = Load(mobu, 1, -1);
  EXPECT_TRUE(skipped.first_frame_t_pose);
  EXPECT_EQ(skipped.notes.size(), 1u);
  // Resampled to 4x the source rate, frames 1..3 still blend in the T-pose: the note says 4.
  MotionOptions o;
  o.path = mobu;
  o.fps = 480.0;
  const MotionClip fast = LoadMotionClip(o, Table1Body()).value();
  ASSERT_EQ(fast.notes.size(), 2u);
  EXPECT_NE(fast.notes[1].find("--frames 4:"), std::string::npos) << fast.notes[1];
  // A clip without one.
  const MotionClip walk = Load(kMocap + "131_01.bvh", 0, 5);
  EXPECT_FALSE(walk.first_frame_t_pose);
  EXPECT_EQ(walk.notes.size(), 1u);
}

}  // namespace
}  // namespace silmocap
