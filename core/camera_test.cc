#include "core/camera.h"

#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace silmocap {
namespace {

TEST(Camera, OrthographicProjectionMatchesEq4AndRayRoundTrips) {
  Camera cam;  // orthographic, 200 px/m, principal point (320, 240)
  const glm::dvec2 p = cam.Project({0.5, 0.25, -2.0});
  EXPECT_DOUBLE_EQ(p.x, 320.0 + 100.0);
  EXPECT_DOUBLE_EQ(p.y, 240.0 - 50.0);  // image y down, camera y up
  EXPECT_DOUBLE_EQ(cam.LocalScale({0, 0, -7}), 200.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 100; ++i) {
    const glm::dvec3 x(u(rng), u(rng), u(rng) - 3.0);
    const glm::dvec2 px = cam.Project(x);
    glm::dvec3 o, d;
    cam.Ray(px.x, px.y, &o, &d);
    // The ray passes through x: same x, y; it travels along -z from in front of everything.
    EXPECT_NEAR(o.x, x.x, 1e-12);
    EXPECT_NEAR(o.y, x.y, 1e-12);
    EXPECT_GT(o.z, x.z);
    EXPECT_EQ(d, glm::dvec3(0, 0, -1));
  }
}

TEST(Camera, PerspectiveProjectionAndRayRoundTrip) {
  Camera cam;
  cam.type = CameraType::kPerspective;
  cam.focal_px = 800.0;
  const glm::dvec2 p = cam.Project({0.5, 0.25, -5.0});
  EXPECT_DOUBLE_EQ(p.x, 320.0 + 800.0 * 0.5 / 5.0);
  EXPECT_DOUBLE_EQ(p.y, 240.0 - 800.0 * 0.25 / 5.0);
  EXPECT_DOUBLE_EQ(cam.LocalScale({0, 0, -4.0}), 200.0);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const glm::dvec3 x(u(rng), u(rng), -4.0 + u(rng));
    const glm::dvec2 px = cam.Project(x);
    glm::dvec3 o, d;
    cam.Ray(px.x, px.y, &o, &d);
    EXPECT_NEAR(glm::length(d), 1.0, 1e-12);
    // x lies on the ray: x - o is parallel to d and in front.
    const glm::dvec3 v = x - o;
    EXPECT_NEAR(glm::length(glm::cross(v, d)), 0.0, 1e-9);
    EXPECT_GT(glm::dot(v, d), 0.0);
  }
}

TEST(Camera, WorldToCameraTransform) {
  Camera cam;
  // 90 degrees about y: world +x -> camera -z (glm column-major: columns are images of the axes).
  cam.camera_from_world_rotation =
      glm::dmat3(glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0));
  cam.camera_from_world_translation = {0, -1, -3};
  const glm::dvec3 c = cam.CameraFromWorld({1, 1, 0});
  EXPECT_NEAR(c.x, 0.0, 1e-12);
  EXPECT_NEAR(c.y, 0.0, 1e-12);
  EXPECT_NEAR(c.z, -4.0, 1e-12);
}

TEST(Camera, ValidateAndParse) {
  Camera cam;
  EXPECT_TRUE(cam.Validate().ok());
  cam.width_px = 0;
  Status s = cam.Validate();
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("0x480"), std::string::npos) << s.message();
  cam = Camera();
  cam.scale_px_per_m = -1;
  EXPECT_NE(cam.Validate().message().find("scale_px_per_m"), std::string::npos);
  EXPECT_EQ(ParseCameraType("perspective").value(), CameraType::kPerspective);
  EXPECT_EQ(CameraTypeName(CameraType::kOrthographic), "orthographic");
  const StatusOr<CameraType> bad = ParseCameraType("fisheye");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("'fisheye'"), std::string::npos);
}

}  // namespace
}  // namespace silmocap
