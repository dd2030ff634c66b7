#include "core/bvh_writer.h"

#include <cstdio>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/bvh.h"
#include "core/file_io.h"
#include "core/frame_records.h"

namespace silmocap {
namespace {

std::string TempPath(const std::string& name) {
  return std::string(SILMOCAP_BINARY_DIR) + "/bvh_writer_test_" + name;
}

// Random directions over the whole sphere and a random torso yaw.
std::vector<SkeletonPose> RandomPoses(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 360.0), tilt(-89.0, 89.0), pos(-2.0, 2.0);
  std::vector<SkeletonPose> poses;
  for (int i = 0; i < n; ++i) {
    PoseParams p;
    for (double& v : p.v) v = angle(rng);
    for (Segment s : kLimbSegments) p.set_tilt_deg(s, tilt(rng));
    p.torso_tilt_deg() = tilt(rng);
    p.torso_yaw_deg() = angle(rng) - 180.0;
    p.set_pelvis({pos(rng), pos(rng), pos(rng)});
    poses.push_back(ToSkeleton(p));
  }
  // Degenerate-looking but valid cases: the rest pose itself and limbs exactly opposite their
  // rest bones (the half-turn branch of the minimal rotation).
  SkeletonPose rest;
  rest.direction = {glm::dvec3(0, 1, 0),
                    glm::dvec3(0, 1, 0),
                    glm::dvec3(0, -1, 0),
                    glm::dvec3(0, -1, 0),
                    glm::dvec3(0, -1, 0),
                    glm::dvec3(0, -1, 0),
                    glm::dvec3(0, -1, 0),
                    glm::dvec3(0, -1, 0),
                    glm::dvec3(0, -1, 0),
                    glm::dvec3(0, -1, 0)};
  poses.push_back(rest);
  SkeletonPose up = rest;
  for (Segment s : kLimbSegments) up.direction[Index(s)] = glm::dvec3(0, 1, 0);
  up.direction[Index(Segment::kHead)] = glm::dvec3(0, -1, 0);
  poses.push_back(up);
  return poses;
}

TEST(WriteModelBvh, RoundTripReproducesForwardKinematics) {
  const BodyDimensions body = PerturbBody(Table1Body(1.8), 0.1, 3);
  const std::vector<SkeletonPose> poses = RandomPoses(50, 11);
  const std::string path = TempPath("roundtrip.bvh");
  ASSERT_TRUE(WriteModelBvh(path, poses, body, 25.0).ok());

  // Through the generic reader: BVH FK joint positions equal the model's FK.
  const StatusOr<BvhClip> clip = ReadBvh(path);
  ASSERT_TRUE(clip.ok()) << clip.status().message();
  ASSERT_EQ(clip->num_frames, static_cast<int>(poses.size()));
  EXPECT_NEAR(clip->frame_time_s, 0.04, 1e-9);
  for (size_t f = 0; f < poses.size(); ++f) {
    const auto expected = ForwardKinematics(poses[f], body);
    const BvhGlobalPose g = BvhForwardKinematics(*clip, static_cast<int>(f));
    for (int j = 0; j < kNumJoints; ++j) {
      const int bj = clip->FindJoint(JointName(JointAt(j))).value();
      ASSERT_LT(glm::length(g.position[bj] - expected[j]), 1e-6)
          << "frame " << f << " joint " << JointName(JointAt(j));
    }
  }

  // Through ReadModelBvh: poses and body come back.
  BodyDimensions read_body;
  double fps = 0.0;
  const StatusOr<std::vector<SkeletonPose>> back = ReadModelBvh(path, &read_body, &fps);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_NEAR(fps, 25.0, 1e-6);
  for (int s = 0; s < kNumSegments; ++s) EXPECT_NEAR(read_body.length_m[s], body.length_m[s], 1e-7);
  EXPECT_NEAR(read_body.shoulder_offset_m, body.shoulder_offset_m, 1e-7);
  EXPECT_NEAR(read_body.hip_offset_m, body.hip_offset_m, 1e-7);
  for (size_t f = 0; f < poses.size(); ++f) {
    const auto a = ForwardKinematics(poses[f], body);
    const auto b = ForwardKinematics((*back)[f], read_body);
    for (int j = 0; j < kNumJoints; ++j) ASSERT_LT(glm::length(a[j] - b[j]), 1e-6);
  }
  std::remove(path.c_str());
}

TEST(WriteModelBvh, SameInputSameBytes) {
  const BodyDimensions body = Table1Body();
  const std::vector<SkeletonPose> poses = RandomPoses(5, 2);
  const std::string a = TempPath("det_a.bvh"), b = TempPath("det_b.bvh");
  ASSERT_TRUE(WriteModelBvh(a, poses, body, 30.0).ok());
  ASSERT_TRUE(WriteModelBvh(b, poses, body, 30.0).ok());
  EXPECT_EQ(ReadFileToString(a).value(), ReadFileToString(b).value());
  const std::string text = ReadFileToString(a).value();
  EXPECT_NE(text.find("ROOT pelvis"), std::string::npos);
  EXPECT_NE(text.find("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"),
            std::string::npos);
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(WriteModelBvh, BadArgumentsLeaveNoFile) {
  const BodyDimensions body = Table1Body();
  const std::string path = TempPath("bad.bvh");
  std::remove(path.c_str());
  EXPECT_EQ(WriteModelBvh(path, {}, body, 25.0).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(WriteModelBvh(path, RandomPoses(1, 1), body, 0.0).code(), StatusCode::kInvalidArgument);
  std::vector<SkeletonPose> bad = RandomPoses(3, 1);
  bad[2].direction[Index(Segment::kLeftLowerArm)] = glm::dvec3(0.0);
  const Status s = WriteModelBvh(path, bad, body, 25.0);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("left_lower_arm"), std::string::npos) << s.message();
  EXPECT_FALSE(ReadFileToString(path).ok()) << "a failed write left a file behind";
}

TEST(ReadModelBvh, ForeignSkeletonIsAnError) {
  const StatusOr<std::vector<SkeletonPose>> r =
      ReadModelBvh(std::string(SILMOCAP_SOURCE_DIR) + "/data/mocap/131_01.bvh", nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(r.status().message().find("no joint 'pelvis'"), std::string::npos)
      << r.status().message();
}

}  // namespace
}  // namespace silmocap
