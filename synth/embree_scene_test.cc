#include "synth/embree_scene.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace silmocap {
namespace {

CylinderShape VerticalCylinder(double ru, double rv) {
  CylinderShape c;
  c.base = glm::dvec3(0, 0, 0);
  c.axis = glm::dvec3(0, 1, 0);
  c.length_m = 1.0;
  c.u_axis = glm::dvec3(1, 0, 0);
  c.v_axis = glm::dvec3(0, 0, 1);
  c.u_radius_m = ru;
  c.v_radius_m = rv;
  return c;
}

TEST(IntersectCylinder, SideHitHasRadialNormal) {
  const CylinderShape c = VerticalCylinder(0.2, 0.2);
  double t = 0;
  glm::dvec3 n;
  ASSERT_TRUE(IntersectCylinder(c, {0, 0.5, 5}, {0, 0, -1}, 0, 1e9, &t, &n));
  EXPECT_NEAR(t, 4.8, 1e-12);
  EXPECT_NEAR(n.z, 1.0, 1e-12);
  // Off-centre: x = 0.1 hits at z = sqrt(0.04 - 0.01).
  ASSERT_TRUE(IntersectCylinder(c, {0.1, 0.5, 5}, {0, 0, -1}, 0, 1e9, &t, &n));
  EXPECT_NEAR(t, 5 - std::sqrt(0.03), 1e-12);
  EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
  EXPECT_NEAR(n.x, 0.1 / 0.2, 1e-12);
}

TEST(IntersectCylinder, EllipticCrossSectionUsesBothSemiAxes) {
  const CylinderShape c = VerticalCylinder(0.2, 0.1);  // wide along x, shallow along z
  double t = 0;
  glm::dvec3 n;
  ASSERT_TRUE(IntersectCylinder(c, {0, 0.5, 5}, {0, 0, -1}, 0, 1e9, &t, &n));
  EXPECT_NEAR(t, 4.9, 1e-12);
  ASSERT_TRUE(IntersectCylinder(c, {5, 0.5, 0}, {-1, 0, 0}, 0, 1e9, &t, &n));
  EXPECT_NEAR(t, 4.8, 1e-12);
  EXPECT_FALSE(IntersectCylinder(c, {0.21, 0.5, 5}, {0, 0, -1}, 0, 1e9, &t, &n));
  EXPECT_FALSE(IntersectCylinder(c, {5, 0.5, 0.11}, {-1, 0, 0}, 0, 1e9, &t, &n));
}

TEST(IntersectCylinder, CapsAreFlatAndFinite) {
  const CylinderShape c = VerticalCylinder(0.2, 0.2);
  double t = 0;
  glm::dvec3 n;
  ASSERT_TRUE(IntersectCylinder(c, {0.1, 3, 0}, {0, -1, 0}, 0, 1e9, &t, &n));
  EXPECT_NEAR(t, 2.0, 1e-12);
  EXPECT_NEAR(n.y, 1.0, 1e-12);
  ASSERT_TRUE(IntersectCylinder(c, {0.1, -3, 0}, {0, 1, 0}, 0, 1e9, &t, &n));
  EXPECT_NEAR(t, 3.0, 1e-12);
  EXPECT_NEAR(n.y, -1.0, 1e-12);
  // Passing above the top cap or beyond t_max misses.
  EXPECT_FALSE(IntersectCylinder(c, {0, 1.01, 5}, {0, 0, -1}, 0, 1e9, &t, &n));
  EXPECT_FALSE(IntersectCylinder(c, {0, 0.5, 5}, {0, 0, -1}, 0, 4.0, &t, &n));
}

TEST(BodyCylinders, TorsoFrameFollowsTorsoLeft) {
  SkeletonPose pose;
  for (auto& d : pose.direction) d = glm::dvec3(0, -1, 0);
  pose.direction[Index(Segment::kTorso)] = glm::dvec3(0, 1, 0);
  pose.direction[Index(Segment::kHead)] = glm::dvec3(0, 1, 0);
  pose.torso_left = glm::dvec3(0, 0, -1);  // performer faces image right (yaw +90)
  const BodyDimensions body = Table1Body(1.75, 0.5);
  const auto shapes = BodyCylinders(pose, body);
  const CylinderShape& torso = shapes[Index(Segment::kTorso)];
  EXPECT_NEAR(torso.u_axis.z, -1.0, 1e-12);
  EXPECT_NEAR(torso.u_radius_m, 0.5 * body.diameter(Segment::kTorso), 1e-12);
  EXPECT_NEAR(torso.v_radius_m, 0.25 * body.diameter(Segment::kTorso), 1e-12);
  // v = cross(left, torso_dir) = cross(-z, y) = +x, the facing direction (the depth axis).
  EXPECT_NEAR(torso.v_axis.x, 1.0, 1e-12);
  EXPECT_NEAR(torso.length_m, body.length(Segment::kTorso), 1e-12);
  for (const CylinderShape& c : shapes) {
    EXPECT_NEAR(glm::dot(c.axis, c.u_axis), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(c.axis, c.v_axis), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(c.u_axis, c.v_axis), 0.0, 1e-12);
  }
}

TEST(EmbreeScene, AgreesWithAnalyticNearestHit) {
  auto scene = EmbreeScene::Create();
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  std::array<CylinderShape, kNumSegments> shapes;
  for (int i = 0; i < kNumSegments; ++i) {
    shapes[i] = VerticalCylinder(0.05, 0.05);
    shapes[i].base = glm::dvec3(0.2 * i, 0, -0.03 * i);
  }
  ASSERT_TRUE((*scene)->Build(shapes).ok());
  int hits = 0;
  for (int k = 0; k < 400; ++k) {
    // Float-exact origins: Embree rays are float, and grazing rays must agree bit for bit.
    const glm::dvec3 o(static_cast<float>(-0.1 + 0.006 * k), 0.5, 10);
    const glm::dvec3 d(0, 0, -1);
    int best = -1;
    double best_t = 1e30;
    for (int i = 0; i < kNumSegments; ++i) {
      double t;
      glm::dvec3 n;
      if (IntersectCylinder(shapes[i], o, d, 0, best_t, &t, &n)) {
        best = i;
        best_t = t;
      }
    }
    const SceneHit h = (*scene)->Intersect(o, d);
    EXPECT_EQ(h.segment, best) << "ray " << k;
    if (best >= 0) {
      ++hits;
      EXPECT_NEAR(h.t, best_t, 1e-4);
    }
  }
  EXPECT_GT(hits, 100);
  // Packets give the same answers as single rays, including partly filled packets.
  for (int k0 = 0; k0 < 400; k0 += 7) {
    glm::dvec3 o[8], d[8];
    SceneHit h[8];
    const int count = 1 + (k0 / 7) % 8;
    for (int i = 0; i < count; ++i) {
      o[i] = glm::dvec3(static_cast<float>(-0.1 + 0.006 * (k0 + i)), 0.5, 10);
      d[i] = glm::dvec3(0, 0, -1);
    }
    (*scene)->Intersect8(o, d, count, h);
    for (int i = 0; i < count; ++i) {
      const SceneHit single = (*scene)->Intersect(o[i], d[i]);
      EXPECT_EQ(h[i].segment, single.segment) << "ray " << k0 + i;
      EXPECT_EQ(h[i].t, single.t);
    }
  }
  EXPECT_TRUE((*scene)->Occluded({0, 0.5, 10}, {0, 0, -1}, 0));
  EXPECT_FALSE((*scene)->Occluded({0, 2.0, 10}, {0, 0, -1}, 0));
}

TEST(EmbreeScene, RejectsDegenerateCylinderNamingSegment) {
  auto scene = EmbreeScene::Create();
  ASSERT_TRUE(scene.ok());
  std::array<CylinderShape, kNumSegments> shapes;
  for (auto& s : shapes) s = VerticalCylinder(0.05, 0.05);
  shapes[Index(Segment::kLeftLowerArm)].length_m = 0.0;
  const Status s = (*scene)->Build(shapes);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("left_lower_arm"), std::string::npos);
}

}  // namespace
}  // namespace silmocap
