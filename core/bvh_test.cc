#include "core/bvh.h"

#include <cmath>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/file_io.h"
#include "core/frame_records.h"

namespace silmocap {
namespace {

const std::string kWalk = std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/131_01.bvh";
const std::string kSalsa = std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/60_01_scaled.bvh";

// A small valid file: a root, one chain with mixed channel orders and an End Site.
const char* kSmall =
    "HIERARCHY\n"                                                                 // 1
    "ROOT Hips\n"                                                                 // 2
    "{\n"                                                                         // 3
    "  OFFSET 0 0 0\n"                                                            // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"  // 5
    "  JOINT Knee\n"                                                              // 6
    "  {\n"                                                                       // 7
    "    OFFSET 0 -2 0\n"                                                         // 8
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"                              // 9
    "    End Site\n"                                                              // 10
    "    {\n"                                                                     // 11
    "      OFFSET 0 -3 0\n"                                                       // 12
    "    }\n"                                                                     // 13
    "  }\n"                                                                       // 14
    "}\n"                                                                         // 15
    "MOTION\n"                                                                    // 16
    "Frames: 2\n"                                                                 // 17
    "Frame Time: 0.04\n"                                                          // 18
    "1 2 3 0 0 0 0 0 0\n"                                                         // 19
    "0 0 0 90 0 0 0 90 0\n";                                                      // 20

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

// Asserts that parsing fails with kDataLoss and a message starting "test.bvh:LINE:" and
// containing `what`.
void ExpectError(const std::string& text, int line, const std::string& what) {
  const StatusOr<BvhClip> clip = ParseBvh(text, "test.bvh");
  ASSERT_FALSE(clip.ok()) << "parsed although it should fail at line " << line;
  EXPECT_EQ(clip.status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(clip.status().message().rfind("test.bvh:" + std::to_string(line) + ":", 0), 0u)
      << clip.status().message();
  EXPECT_NE(clip.status().message().find(what), std::string::npos) << clip.status().message();
}

TEST(ParseBvh, SmallFileStructureAndValues) {
  const StatusOr<BvhClip> clip = ParseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(clip.ok()) << clip.status().message();
  ASSERT_EQ(clip->joints.size(), 2u);
  EXPECT_EQ(clip->joints[0].name, "Hips");
  EXPECT_EQ(clip->joints[0].parent, -1);
  EXPECT_EQ(clip->joints[1].name, "Knee");
  EXPECT_EQ(clip->joints[1].parent, 0);
  EXPECT_EQ(clip->joints[1].first_channel, 6);
  EXPECT_EQ(clip->joints[1].channels,
            (std::vector<BvhChannel>{
                BvhChannel::kZrotation, BvhChannel::kXrotation, BvhChannel::kYrotation}));
  EXPECT_TRUE(clip->joints[1].has_end_site);
  EXPECT_DOUBLE_EQ(clip->joints[1].end_site_offset.y, -3.0);
  EXPECT_EQ(clip->num_channels, 9);
  EXPECT_EQ(clip->num_frames, 2);
  EXPECT_DOUBLE_EQ(clip->frame_time_s, 0.04);
  EXPECT_DOUBLE_EQ(clip->FrameValues(1)[3], 90.0);
  EXPECT_EQ(clip->FindJoint("Knee"), std::optional<int>(1));
  EXPECT_FALSE(clip->FindJoint("Elbow").has_value());
}

TEST(BvhForwardKinematics, HandComputedSmallFile) {
  const BvhClip clip = ParseBvh(kSmall, "small.bvh").value();
  // Frame 0: root translated by (1, 2, 3), no rotation.
  BvhGlobalPose g = BvhForwardKinematics(clip, 0);
  EXPECT_NEAR(g.position[1].x, 1.0, 1e-12);
  EXPECT_NEAR(g.position[1].y, 0.0, 1e-12);
  EXPECT_NEAR(g.end_site[1].y, -3.0, 1e-12);
  // Frame 1: root Zrotation 90 turns (0, -2, 0) into (2, 0, 0); the knee's Xrotation 90 (its
  // second channel) turns the end site (0, -3, 0) into (0, 0, -3) locally, then the root's
  // rotation keeps z.
  g = BvhForwardKinematics(clip, 1);
  EXPECT_NEAR(g.position[1].x, 2.0, 1e-12);
  EXPECT_NEAR(g.position[1].y, 0.0, 1e-12);
  EXPECT_NEAR(g.end_site[1].x, 2.0, 1e-12);
  EXPECT_NEAR(g.end_site[1].y, 0.0, 1e-12);
  EXPECT_NEAR(g.end_site[1].z, -3.0, 1e-12);
}

TEST(BvhJointRotation, ListedOrderIsTheMatrixProductOrder) {
  BvhJoint zxy{"j",
               -1,
               {},
               {BvhChannel::kZrotation, BvhChannel::kXrotation, BvhChannel::kYrotation},
               0,
               false,
               {}};
  BvhJoint yxz{"j",
               -1,
               {},
               {BvhChannel::kYrotation, BvhChannel::kXrotation, BvhChannel::kZrotation},
               0,
               false,
               {}};
  const double v[3] = {30.0, 40.0, 50.0};
  const glm::dmat3 expected = BvhAxisRotation(BvhChannel::kZrotation, 30.0) *
                              BvhAxisRotation(BvhChannel::kXrotation, 40.0) *
                              BvhAxisRotation(BvhChannel::kYrotation, 50.0);
  const glm::dmat3 r = BvhJointRotation(zxy, v);
  const glm::dmat3 other = BvhJointRotation(yxz, v);
  double diff_other = 0.0;
  for (int c = 0; c < 3; ++c) {
    for (int row = 0; row < 3; ++row) {
      EXPECT_NEAR(r[c][row], expected[c][row], 1e-12);
      diff_other += std::abs(other[c][row] - expected[c][row]);
    }
  }
  EXPECT_GT(diff_other, 0.1);  // a different order is a different rotation
  // Z rotation by +90 turns x into y (counter-clockwise, column vectors).
  const glm::dvec3 y = BvhAxisRotation(BvhChannel::kZrotation, 90.0) * glm::dvec3(1, 0, 0);
  EXPECT_NEAR(y.y, 1.0, 1e-12);
}

TEST(BvhEulerFromRotation, RoundTripsAllOrdersIncludingGimbalLock) {
  using C = BvhChannel;
  const std::vector<std::vector<C>> orders = {{C::kXrotation, C::kYrotation, C::kZrotation},
                                              {C::kXrotation, C::kZrotation, C::kYrotation},
                                              {C::kYrotation, C::kXrotation, C::kZrotation},
                                              {C::kYrotation, C::kZrotation, C::kXrotation},
                                              {C::kZrotation, C::kXrotation, C::kYrotation},
                                              {C::kZrotation, C::kYrotation, C::kXrotation}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-180.0, 180.0);
  for (const auto& order : orders) {
    for (int trial = 0; trial < 60; ++trial) {
      double a = u(rng), b = u(rng) / 2.0, c = u(rng);
      if (trial == 0) b = 90.0;  // gimbal lock
      if (trial == 1) b = -90.0;
      const glm::dmat3 r = BvhAxisRotation(order[0], a) * BvhAxisRotation(order[1], b) *
                           BvhAxisRotation(order[2], c);
      const glm::dvec3 e = BvhEulerFromRotation(r, order);
      const glm::dmat3 back = BvhAxisRotation(order[0], e[0]) * BvhAxisRotation(order[1], e[1]) *
                              BvhAxisRotation(order[2], e[2]);
      for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) ASSERT_NEAR(back[col][row], r[col][row], 1e-9);
      }
    }
  }
}

TEST(ParseBvh, CrlfCommentsTabsAndBlankLinesParseEqualToLf) {
  std::string spaced = Replace(kSmall, "MOTION", "# a comment line\n\nMOTION");
  spaced = Replace(spaced, "Frame Time: 0.04", "Frame Time:.04  # comment");
  std::string crlf;
  for (char c : spaced) {
    if (c == '\n') {
      crlf += "\r\n";
    } else if (c == ' ') {
      crlf += "\t ";
    } else {
      crlf += c;
    }
  }
  crlf = "# leading comment\r\n\r\n" + crlf + "\r\n\r\n";
  const StatusOr<BvhClip> a = ParseBvh(kSmall, "lf.bvh");
  const StatusOr<BvhClip> b = ParseBvh(crlf, "crlf.bvh");
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  ASSERT_EQ(a->joints.size(), b->joints.size());
  for (size_t j = 0; j < a->joints.size(); ++j) {
    EXPECT_EQ(a->joints[j].name, b->joints[j].name);
    EXPECT_EQ(a->joints[j].channels, b->joints[j].channels);
    EXPECT_EQ(a->joints[j].offset, b->joints[j].offset);
  }
  EXPECT_EQ(a->frames, b->frames);
  EXPECT_EQ(a->frame_time_s, b->frame_time_s);
}

TEST(ParseBvh, FrameTimeSpellings) {
  for (const char* label : {"FrameTime: 0.04", "Frame time : 0.04", "Frame Time:0.04"}) {
    const StatusOr<BvhClip> clip = ParseBvh(Replace(kSmall, "Frame Time: 0.04", label), "t.bvh");
    ASSERT_TRUE(clip.ok()) << label << ": " << clip.status().message();
    EXPECT_DOUBLE_EQ(clip->frame_time_s, 0.04);
  }
}

TEST(ParseBvh, MalformedFilesGiveLineNumberedErrors) {
  const std::string s = kSmall;
  ExpectError(Replace(s, "Zrotation Xrotation Yrotation", "Zrotation Xrotation Wrotation"),
              9,
              "found 'Wrotation'");
  ExpectError(Replace(s, "CHANNELS 3", "CHANNELS 7"), 9, "channel count");
  ExpectError(Replace(s, "OFFSET 0 -2 0", "OFFSET 0 -2 zero"), 8, "found 'zero'");
  ExpectError(Replace(s, "0 0 0 90 0 0 0 90 0", "0 0 0 90 0 0 0 90"), 20, "expected 9 values");
  ExpectError(Replace(s, "0 0 0 90 0 0 0 90 0", "0 0 0 90 0 0 0 90 0 1"), 20, "found more");
  ExpectError(Replace(s, "1 2 3 0 0 0", "1 2 x 0 0 0"), 19, "found 'x'");
  ExpectError(Replace(s, "1 2 3 0 0 0", "1 2 nan 0 0 0"), 19, "found 'nan'");
  ExpectError(Replace(s, "MOTION\n", "MOTIONS\n"), 16, "'MOTION'");
  ExpectError(Replace(s, "Frames: 2", "Frames: 3"), 21, "expected 3 frames");
  ExpectError(Replace(s, "Frames: 2", "Frames: 1"), 20, "expected end of file after 1 frames");
  ExpectError(Replace(s, "Frames: 2", "Frames: two"), 17, "frame count");
  ExpectError(Replace(s, "Frame Time: 0.04", "Frame Time: -1"), 18, "frame time > 0");
  ExpectError(Replace(s, "Frame Time: 0.04", "Speed: 3"), 18, "Frame Time");
  ExpectError(Replace(s, "    End Site\n", "    End Sight\n"), 10, "'Site'");
  ExpectError(Replace(s, "  JOINT Knee\n", "  JOINT\n"), 6, "joint name");
  ExpectError(Replace(s, "  JOINT Knee\n", "  BONE Knee\n"), 6, "found 'BONE'");
  ExpectError(Replace(s, "ROOT Hips", "ROOTS Hips"), 2, "'ROOT'");
  ExpectError(s.substr(0, s.find("MOTION")), 16, "found end of file");
  ExpectError(s.substr(0, s.find("  }\n}\n")), 14, "found end of file");
}

TEST(ParseBvh, SizeAndRangeLimitsAreErrorsNamingTheLimit) {
  const std::string s = kSmall;
  ExpectError(Replace(s, "Frames: 2", "Frames: 1000000000"), 17, "more than the 10000000 frames");
  ExpectError(Replace(s, "CHANNELS 3", "CHANNELS 1000"), 9, "channel count from 0 to 6");
  ExpectError(Replace(s, "Frame Time: 0.04", "Frame Time: 1e-300"), 18, "outside [0.0001, 60] s");
  ExpectError(Replace(s, "Frame Time: 0.04", "Frame Time: 1e300"), 18, "outside [0.0001, 60] s");
}

TEST(ParseBvh, DeclaredFramesAllocateOnlyAsValuesArrive) {
  // 100 bytes declaring 4e8 frames of one channel used to allocate 3.2 GB before the first frame
  // line; now the storage never exceeds what the text could hold (fuzz_bvh, run with
  // -malloc_limit_mb=512 by scripts/fuzz, fails on any regression).
  const std::string tiny =
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nMOTION\n"
      "Frames: 9000000\nFrame Time: 0.04\n1\n";
  const StatusOr<BvhClip> clip = ParseBvh(tiny, "test.bvh");
  ASSERT_FALSE(clip.ok());
  EXPECT_NE(clip.status().message().find("expected 9000000 frames"), std::string::npos)
      << clip.status().message();
}

TEST(ReadBvh, DeviceAndDirectoryAreNotRead) {
  const StatusOr<BvhClip> dev = ReadBvh("/dev/zero");
  ASSERT_FALSE(dev.ok());
  EXPECT_NE(dev.status().message().find("not a regular file"), std::string::npos);
  const StatusOr<BvhClip> dir = ReadBvh(SILMOCAP_SOURCE_DIR);
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.status().message().find("not a regular file"), std::string::npos);
}

TEST(ParseBvh, TruncatedRealFileNeverCrashesAndAlwaysErrs) {
  const StatusOr<std::string> text = ReadFileToString(kWalk);
  ASSERT_TRUE(text.ok()) << text.status().message();
  const size_t motion = text->find("MOTION");
  ASSERT_NE(motion, std::string::npos);
  // Every byte offset of the hierarchy (small) and a spread of offsets through the motion data.
  // Cutting right after a frame's line end leaves a valid-looking file with too few frames, and
  // cutting a number short may still parse as a number, but the frame count catches both as
  // long as the cut is before the last frame's line.
  const size_t last_line = text->rfind('\n', text->size() - 3);
  std::vector<size_t> cuts;
  for (size_t n = 0; n < motion + 60; ++n) cuts.push_back(n);
  for (size_t n = motion + 60; n < last_line; n += 997) cuts.push_back(n);
  cuts.push_back(last_line);
  for (size_t n : cuts) {
    const StatusOr<BvhClip> clip = ParseBvh(std::string_view(*text).substr(0, n), "cut.bvh");
    ASSERT_FALSE(clip.ok()) << "truncated at byte " << n << " parsed";
    EXPECT_EQ(clip.status().code(), StatusCode::kDataLoss);
    ASSERT_EQ(clip.status().message().rfind("cut.bvh:", 0), 0u) << clip.status().message();
  }
}

TEST(ReadBvh, RealCmuWalk) {
  const StatusOr<BvhClip> clip = ReadBvh(kWalk);
  ASSERT_TRUE(clip.ok()) << clip.status().message();
  EXPECT_EQ(clip->num_frames, 994);
  EXPECT_EQ(clip->joints.size(), 31u);
  EXPECT_EQ(clip->num_channels, 96);
  EXPECT_NEAR(clip->frame_time_s, 1.0 / 120.0, 1e-6);
  const int knee = clip->FindJoint("LeftKnee").value();
  const int ankle = clip->FindJoint("LeftAnkle").value();
  // Bone lengths are the same in every frame (rigid skeleton).
  const double rest = glm::length(clip->joints[ankle].offset);
  for (int f = 0; f < clip->num_frames; f += 97) {
    const BvhGlobalPose g = BvhForwardKinematics(*clip, f);
    EXPECT_NEAR(glm::length(g.position[ankle] - g.position[knee]), rest, 1e-9);
  }
  // Mixed channel orders are kept per joint.
  EXPECT_EQ(clip->joints[0].channels[3], BvhChannel::kZrotation);
  EXPECT_EQ(clip->joints[0].channels[4], BvhChannel::kYrotation);
  const int shoulder = clip->FindJoint("LeftShoulder").value();
  EXPECT_EQ(clip->joints[shoulder].channels[1], BvhChannel::kXrotation);
}

TEST(ReadBvh, RealSecondLifeSalsa) {
  const StatusOr<BvhClip> clip = ReadBvh(kSalsa);
  ASSERT_TRUE(clip.ok()) << clip.status().message();
  EXPECT_EQ(clip->num_frames, 2242);
  EXPECT_TRUE(clip->FindJoint("lThigh").has_value());
}

TEST(ReadBvh, MissingFileIsNotFound) {
  const StatusOr<BvhClip> clip = ReadBvh("/nonexistent/walk.bvh");
  ASSERT_FALSE(clip.ok());
  EXPECT_EQ(clip.status().code(), StatusCode::kNotFound);
  EXPECT_NE(clip.status().message().find("/nonexistent/walk.bvh"), std::string::npos);
}

TEST(InterpolateBvhPose, MidpointOfTwoFrames) {
  const BvhClip clip = ParseBvh(kSmall, "small.bvh").value();
  const BvhLocalPose mid =
      InterpolateBvhPose(BvhLocalPoseAt(clip, 0), BvhLocalPoseAt(clip, 1), 0.5);
  EXPECT_NEAR(mid.translation[0].x, 0.5, 1e-12);
  // Root: half of Zrotation 90 = 45 degrees about z.
  const BvhGlobalPose g = BvhForwardKinematics(clip, mid);
  const glm::dvec3 bone = g.position[1] - g.position[0];
  EXPECT_NEAR(bone.x, 2.0 * std::sin(M_PI / 4), 1e-9);
  EXPECT_NEAR(bone.y, -2.0 * std::cos(M_PI / 4), 1e-9);
}

}  // namespace
}  // namespace silmocap
