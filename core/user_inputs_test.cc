#include "core/user_inputs.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/frame_records.h"

namespace silmocap {
namespace {

constexpr const char* kExample = R"(# frames are indices into the solved input
keyframes:
  - frame: 0
    orientation: forward-left
    directions:
      left_upper_arm: toward
      right_lower_leg: away
    joints:
      left_wrist: [312.5, 200.0]
  - frame: 12
    directions: {left_upper_arm: away}
)";

TEST(UserInputs, ParsesDocumentedExample) {
  StatusOr<UserInputs> in = UserInputs::FromYamlString(kExample, "inputs.yaml");
  ASSERT_TRUE(in.ok()) << in.status().message();
  ASSERT_EQ(in->entries().size(), 2u);
  const KeyframeInput& e0 = in->entries()[0];
  EXPECT_EQ(e0.frame, 0);
  EXPECT_EQ(e0.orientation, BodyOrientation::kForwardLeft);
  EXPECT_EQ(e0.direction[Index(Segment::kLeftUpperArm)], DepthDirection::kToward);
  EXPECT_EQ(e0.direction[Index(Segment::kRightLowerLeg)], DepthDirection::kAway);
  EXPECT_FALSE(e0.direction[Index(Segment::kTorso)].has_value());
  ASSERT_EQ(e0.joints_px.count(Joint::kLeftWrist), 1u);
  EXPECT_DOUBLE_EQ(e0.joints_px.at(Joint::kLeftWrist).x, 312.5);
  EXPECT_DOUBLE_EQ(e0.joints_px.at(Joint::kLeftWrist).y, 200.0);
  // 1 orientation + 2 directions + 1 joint, then 1 direction.
  EXPECT_EQ(e0.CountInputs(), 4);
  EXPECT_EQ(in->CountInputs(), 5);
}

TEST(UserInputs, CarriesOrientationAndDirectionsForwardButNotJoints) {
  StatusOr<UserInputs> in = UserInputs::FromYamlString(kExample, "inputs.yaml");
  ASSERT_TRUE(in.ok());
  const EffectiveInputs at5 = in->At(5);
  EXPECT_EQ(at5.orientation, BodyOrientation::kForwardLeft);
  EXPECT_EQ(at5.direction[Index(Segment::kRightLowerLeg)], DepthDirection::kAway);
  EXPECT_EQ(at5.direction[Index(Segment::kLeftUpperArm)], DepthDirection::kToward);
  EXPECT_TRUE(at5.joints_px.empty());  // joints apply to their own frame only
  EXPECT_EQ(in->At(0).joints_px.size(), 1u);
  const EffectiveInputs at20 = in->At(20);
  EXPECT_EQ(at20.direction[Index(Segment::kLeftUpperArm)], DepthDirection::kAway);
  EXPECT_EQ(at20.direction[Index(Segment::kRightLowerLeg)], DepthDirection::kAway);
}

TEST(UserInputs, DefaultsBeforeAnythingIsStated) {
  UserInputs in;
  KeyframeInput e;
  e.frame = 10;
  e.orientation = BodyOrientation::kBackwardRight;
  in.Add(e);
  const EffectiveInputs at3 = in.At(3);
  EXPECT_EQ(at3.orientation, BodyOrientation::kForwardLeft);
  for (DepthDirection d : at3.direction) EXPECT_EQ(d, DepthDirection::kToward);
  EXPECT_EQ(in.At(10).orientation, BodyOrientation::kBackwardRight);
}

TEST(UserInputs, OrientationAtIsNoneUntilStatedThenCarriedForward) {
  UserInputs in;
  KeyframeInput e;
  e.frame = 10;
  e.orientation = BodyOrientation::kLeft;
  in.Add(e);
  KeyframeInput directions_only;
  directions_only.frame = 20;
  directions_only.direction[Index(Segment::kTorso)] = DepthDirection::kAway;
  in.Add(directions_only);
  e.frame = 30;
  e.orientation = BodyOrientation::kForwardRight;
  in.Add(e);
  EXPECT_FALSE(in.OrientationAt(9).has_value());  // At(9) would report the default class
  EXPECT_EQ(in.OrientationAt(10), BodyOrientation::kLeft);
  EXPECT_EQ(in.OrientationAt(25), BodyOrientation::kLeft);
  EXPECT_EQ(in.OrientationAt(30), BodyOrientation::kForwardRight);
  EXPECT_EQ(in.OrientationAt(1000), BodyOrientation::kForwardRight);
}

TEST(UserInputs, AddingTheSameFrameTwiceMergesLaterWins) {
  UserInputs in;
  KeyframeInput a;
  a.frame = 4;
  a.orientation = BodyOrientation::kLeft;
  a.direction[Index(Segment::kTorso)] = DepthDirection::kAway;
  a.joints_px[Joint::kNeck] = {1.0, 2.0};
  KeyframeInput b;
  b.frame = 4;
  b.orientation = BodyOrientation::kRight;
  b.joints_px[Joint::kNeck] = {3.0, 4.0};
  b.joints_px[Joint::kLeftKnee] = {5.0, 6.0};
  KeyframeInput c;
  c.frame = 1;
  in.Add(a);
  in.Add(b);
  in.Add(c);
  ASSERT_EQ(in.entries().size(), 2u);
  EXPECT_EQ(in.entries()[0].frame, 1);  // kept sorted
  const KeyframeInput& m = in.entries()[1];
  EXPECT_EQ(m.orientation, BodyOrientation::kRight);
  EXPECT_EQ(m.direction[Index(Segment::kTorso)], DepthDirection::kAway);  // kept from a
  EXPECT_DOUBLE_EQ(m.joints_px.at(Joint::kNeck).x, 3.0);
  EXPECT_EQ(m.joints_px.size(), 2u);
}

TEST(UserInputs, YamlRoundTripIsLossless) {
  UserInputs in;
  KeyframeInput a;
  a.frame = 0;
  a.orientation = BodyOrientation::kBackwardLeft;
  a.direction[Index(Segment::kLeftLowerLeg)] = DepthDirection::kAway;
  a.direction[Index(Segment::kTorso)] = DepthDirection::kToward;
  a.joints_px[Joint::kRightAnkle] = {0.1 + 0.2, 1.0 / 3.0};
  KeyframeInput b;
  b.frame = 17;
  b.direction[Index(Segment::kRightUpperArm)] = DepthDirection::kAway;
  in.Add(a);
  in.Add(b);
  const std::string text = in.ToYamlString();
  StatusOr<UserInputs> back = UserInputs::FromYamlString(text, "roundtrip");
  ASSERT_TRUE(back.ok()) << back.status().message() << "\n" << text;
  EXPECT_EQ(back->ToYamlString(), text);
  ASSERT_EQ(back->entries().size(), 2u);
  EXPECT_EQ(back->entries()[0].joints_px.at(Joint::kRightAnkle).x, 0.1 + 0.2);
  EXPECT_EQ(back->entries()[0].joints_px.at(Joint::kRightAnkle).y, 1.0 / 3.0);
  EXPECT_EQ(back->CountInputs(), in.CountInputs());
}

TEST(UserInputs, WriteThenReadFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "silmocap_user_inputs_test.yaml").string();
  UserInputs in;
  KeyframeInput a;
  a.frame = 3;
  a.orientation = BodyOrientation::kRight;
  in.Add(a);
  ASSERT_TRUE(in.WriteYaml(path).ok());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  StatusOr<UserInputs> back = UserInputs::ReadYaml(path);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->At(3).orientation, BodyOrientation::kRight);
  std::filesystem::remove(path);
}

TEST(UserInputs, EmptyDocumentMeansDefaults) {
  StatusOr<UserInputs> in = UserInputs::FromYamlString("# nothing\n", "empty.yaml");
  ASSERT_TRUE(in.ok());
  EXPECT_EQ(in->CountInputs(), 0);
}

TEST(UserInputs, MissingFileNamesThePath) {
  StatusOr<UserInputs> in = UserInputs::ReadYaml("/nonexistent/inputs.yaml");
  ASSERT_FALSE(in.ok());
  EXPECT_NE(in.status().message().find("/nonexistent/inputs.yaml"), std::string::npos);
}

struct MalformedCase {
  const char* name;
  const char* text;
  const char* expected;  // substring of the message (file:line and key path)
};

class UserInputsMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(UserInputsMalformed, ReportsFileLineAndKey) {
  StatusOr<UserInputs> in = UserInputs::FromYamlString(GetParam().text, "in.yaml");
  ASSERT_FALSE(in.ok()) << GetParam().name;
  EXPECT_NE(in.status().message().find(GetParam().expected), std::string::npos)
      << GetParam().name << ": " << in.status().message();
}

INSTANTIATE_TEST_SUITE_P(
    AllCases,
    UserInputsMalformed,
    ::testing::Values(
        MalformedCase{
            "UnknownTopKey", "keyframes: []\nextra: 1\n", "in.yaml:2: extra: unknown key"},
        MalformedCase{"RootNotMap", "- 1\n- 2\n", "in.yaml:1: (root)"},
        MalformedCase{
            "KeyframesNotList", "keyframes: 3\n", "in.yaml:1: keyframes: expected a list"},
        MalformedCase{"EntryNotMap", "keyframes:\n  - 5\n", "in.yaml:2: keyframes[0]"},
        MalformedCase{"MissingFrame",
                      "keyframes:\n  - orientation: left\n",
                      "in.yaml:2: keyframes[0].frame: missing"},
        MalformedCase{"FrameNotInteger",
                      "keyframes:\n  - frame: abc\n",
                      "in.yaml:2: keyframes[0].frame: 'abc' is not an integer"},
        MalformedCase{"NegativeFrame",
                      "keyframes:\n  - frame: -2\n",
                      "in.yaml:2: keyframes[0].frame: -2 must be >= 0"},
        MalformedCase{"UnknownEntryKey",
                      "keyframes:\n  - frame: 0\n    orientaton: left\n",
                      "in.yaml:3: keyframes[0].orientaton: unknown key"},
        MalformedCase{"BadOrientation",
                      "keyframes:\n  - frame: 0\n    orientation: up\n",
                      "in.yaml:3: keyframes[0].orientation: orientation 'up'"},
        MalformedCase{
            "UnknownSegment",
            "keyframes:\n  - frame: 0\n  - frame: 1\n    directions:\n      left_arm: toward\n",
            "in.yaml:5: keyframes[1].directions.left_arm: unknown segment"},
        MalformedCase{"HeadDirection",
                      "keyframes:\n  - frame: 0\n    directions: {head: away}\n",
                      "keyframes[0].directions.head: the head has no direction"},
        MalformedCase{
            "BadDirection",
            "keyframes:\n  - frame: 0\n    directions:\n      torso: sideways\n",
            "in.yaml:4: keyframes[0].directions.torso: unknown depth direction 'sideways'"},
        MalformedCase{"DirectionsNotMap",
                      "keyframes:\n  - frame: 0\n    directions: [torso]\n",
                      "in.yaml:3: keyframes[0].directions: expected a mapping"},
        MalformedCase{"UnknownJoint",
                      "keyframes:\n  - frame: 0\n    joints:\n      nose: [1, 2]\n",
                      "in.yaml:4: keyframes[0].joints.nose: unknown joint"},
        MalformedCase{"JointWrongArity",
                      "keyframes:\n  - frame: 0\n    joints:\n      neck: [1, 2, 3]\n",
                      "in.yaml:4: keyframes[0].joints.neck: expected [x, y]"},
        MalformedCase{"JointNotNumber",
                      "keyframes:\n  - frame: 0\n    joints:\n      neck: [1, x]\n",
                      "keyframes[0].joints.neck[1]: 'x' is not a finite number"},
        MalformedCase{"JointNan",
                      "keyframes:\n  - frame: 0\n    joints:\n      neck: [.nan, 1]\n",
                      "keyframes[0].joints.neck[0]"},
        MalformedCase{"InvalidYaml", "keyframes:\n  - frame: [0\n", "in.yaml:"},
        MalformedCase{"DuplicateTopKey",
                      "keyframes: []\nkeyframes:\n  - frame: 0\n",
                      "in.yaml:2: keyframes: duplicate key (first given on line 1)"},
        MalformedCase{
            "DuplicateJoint",
            "keyframes:\n  - frame: 0\n    joints:\n      neck: [1, 2]\n      neck: [3, 4]\n",
            "in.yaml:5: keyframes[0].joints.neck: duplicate key"},
        MalformedCase{"JointFarBeyondAnyImage",
                      "keyframes:\n  - frame: 0\n    joints:\n      neck: [1e300, -1e300]\n",
                      "keyframes[0].joints.neck[0]: 1e+300 is outside [-100000, 100000] pixels"}),
    [](const ::testing::TestParamInfo<MalformedCase>& param_info) {
      return param_info.param.name;
    });

TEST(DepthDirection, NamesRoundTripAndUnknownIsNamed) {
  for (DepthDirection d : {DepthDirection::kToward, DepthDirection::kAway}) {
    StatusOr<DepthDirection> back = ParseDepthDirection(DepthDirectionName(d));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back, d);
  }
  StatusOr<DepthDirection> bad = ParseDepthDirection("up");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("'up'"), std::string::npos);
}

}  // namespace
}  // namespace silmocap
