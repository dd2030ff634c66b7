#include "eval/procrustes.h"

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace silmocap {
namespace {

// A non-planar, asymmetric set (so rotation and reflection are fully determined).
std::vector<glm::dvec3> Points() {
  return {{0.0, 0.0, 0.0},
          {0.3, 0.1, -0.2},
          {-0.2, 0.7, 0.1},
          {0.1, -0.6, 0.4},
          {0.5, 0.5, 0.5},
          {-0.4, -0.1, 0.25}};
}

glm::dmat3 RotationAbout(double deg, const glm::dvec3& axis) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(deg), glm::normalize(axis)));
}

TEST(AlignProcrustes, IdenticalSetsGiveZeroErrorAndIdentity) {
  auto r = AlignProcrustes(Points(), Points());
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_NEAR(r->mean_error, 0.0, 1e-12);
  EXPECT_NEAR(r->transform.scale, 1.0, 1e-12);
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r->transform.rotation[c][k], c == k ? 1.0 : 0.0, 1e-12);
  }
}

TEST(AlignProcrustes, RecoversRotationScaleAndTranslation) {
  const glm::dmat3 rot = RotationAbout(37.0, {0.2, 1.0, -0.3});
  const double scale = 2.5;
  const glm::dvec3 shift(1.0, -2.0, 3.0);
  std::vector<glm::dvec3> target;
  for (const auto& p : Points()) target.push_back(scale * (rot * p) + shift);
  auto r = AlignProcrustes(Points(), target);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->mean_error, 0.0, 1e-9);
  EXPECT_NEAR(r->transform.scale, scale, 1e-9);
  EXPECT_NEAR(r->transform.translation.x, shift.x, 1e-9);
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r->transform.rotation[c][k], rot[c][k], 1e-9);
  }
}

TEST(AlignProcrustes, RigidModeKeepsUnitScale) {
  std::vector<glm::dvec3> target;
  for (const auto& p : Points()) target.push_back(2.0 * p);
  ProcrustesOptions rigid;
  rigid.with_scale = false;
  auto r = AlignProcrustes(Points(), target, rigid);
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r->transform.scale, 1.0);
  EXPECT_GT(r->mean_error, 0.1);
}

TEST(AlignProcrustes, ReflectionGuardRefusesMirror) {
  std::vector<glm::dvec3> mirrored;
  for (const auto& p : Points()) mirrored.push_back({-p.x, p.y, p.z});
  auto guarded = AlignProcrustes(Points(), mirrored);
  ASSERT_TRUE(guarded.ok());
  EXPECT_GT(guarded->mean_error, 0.05);
  EXPECT_NEAR(glm::determinant(guarded->transform.rotation), 1.0, 1e-9);

  ProcrustesOptions free;
  free.allow_reflection = true;
  auto unguarded = AlignProcrustes(Points(), mirrored, free);
  ASSERT_TRUE(unguarded.ok());
  EXPECT_NEAR(unguarded->mean_error, 0.0, 1e-9);
  EXPECT_NEAR(glm::determinant(unguarded->transform.rotation), -1.0, 1e-9);
}

TEST(AlignProcrustes, RejectsBadInput) {
  auto pts = Points();
  auto fewer = pts;
  fewer.pop_back();
  EXPECT_FALSE(AlignProcrustes(pts, fewer).ok());
  EXPECT_FALSE(AlignProcrustes({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}).ok());
  auto nan_pts = pts;
  nan_pts[2].y = std::nan("");
  auto r = AlignProcrustes(nan_pts, pts);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("point 2"), std::string::npos);
  std::vector<glm::dvec3> same(4, glm::dvec3(1.0));
  EXPECT_FALSE(AlignProcrustes(same, pts.size() == 4 ? pts : std::vector<glm::dvec3>(4)).ok());
}

}  // namespace
}  // namespace silmocap
