#include "synth/render_frame.h"

#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "synth/background_texture.h"
#include "synth/camera_rig.h"
#include "synth/ground_truth.h"

namespace silmocap {
namespace {

// A hand-built world-frame pose (y up) facing +z, with limbs in all three directions so every
// projection foreshortens something.
SkeletonPose TestPose() {
  SkeletonPose p;
  p.pelvis = glm::dvec3(0.1, 1.0, -0.2);
  auto set = [&](Segment s, glm::dvec3 d) { p.direction[Index(s)] = glm::normalize(d); };
  set(Segment::kTorso, {0.0, 1.0, 0.1});
  set(Segment::kHead, {0.0, 1.0, 0.05});
  set(Segment::kLeftUpperArm, {0.6, -0.8, 0.1});
  set(Segment::kLeftLowerArm, {0.3, -0.3, 0.9});
  set(Segment::kRightUpperArm, {-0.3, -0.9, -0.3});
  set(Segment::kRightLowerArm, {-0.2, -0.5, 0.8});
  set(Segment::kLeftUpperLeg, {0.05, -0.9, 0.4});
  set(Segment::kLeftLowerLeg, {0.0, -1.0, 0.05});
  set(Segment::kRightUpperLeg, {-0.05, -0.95, -0.3});
  set(Segment::kRightLowerLeg, {0.0, -0.9, -0.45});
  p.torso_left = glm::dvec3(1, 0, 0);
  return p;
}

struct RenderSetup {
  BodyDimensions body = Table1Body(1.75, 0.5);
  CameraRig rig;
  std::unique_ptr<FrameRenderer> renderer;
};

RenderSetup MakeSetup(const CameraOptions& co,
                      const FrameRenderOptions& fo,
                      const std::vector<SkeletonPose>& clip = {TestPose()}) {
  RenderSetup s;
  auto rig = MakeCameraRig(clip, s.body, co);
  EXPECT_TRUE(rig.ok()) << rig.status().message();
  s.rig = *rig;
  auto bg = MakeBackground("procedural", co.width_px, co.height_px, fo.seed);
  EXPECT_TRUE(bg.ok());
  auto r = FrameRenderer::Create(s.rig, s.body, *bg, fo);
  EXPECT_TRUE(r.ok()) << r.status().message();
  s.renderer = std::move(*r);
  return s;
}

RenderedFrame RenderOne(const CameraOptions& co,
                        const FrameRenderOptions& fo,
                        const SkeletonPose& pose = TestPose(),
                        int frame = 0) {
  RenderSetup s = MakeSetup(co, fo, {pose});
  RenderedFrame out;
  const Status st = s.renderer->Render(pose, frame, &out);
  EXPECT_TRUE(st.ok()) << st.message();
  return out;
}

// Independent rasterisation: each capped cylinder's orthographic footprint is the convex hull of
// its two projected end ellipses (built here from the joints with OpenCV, not with the
// renderer's intersection code), sampled at pixel centres.
std::vector<cv::Mat> AnalyticFootprints(const FrameTruth& truth,
                                        const BodyDimensions& body,
                                        const Camera& cam,
                                        const SkeletonPose& camera_pose) {
  std::vector<cv::Mat> out;
  for (int i = 0; i < kNumSegments; ++i) {
    const Segment s = SegmentAt(i);
    const glm::dvec3 a = truth.joints3d[Index(ProximalJoint(s))];
    const glm::dvec3 b = truth.joints3d[Index(DistalJoint(s))];
    const glm::dvec3 axis = glm::normalize(b - a);
    glm::dvec3 u =
        s == Segment::kTorso ? camera_pose.torso_left : glm::cross(axis, glm::dvec3(0.3, 0.5, 0.7));
    u = glm::normalize(u - glm::dot(u, axis) * axis);
    const glm::dvec3 v = glm::cross(axis, u);
    const double ru = 0.5 * body.diameter(s);
    const double rv = s == Segment::kTorso ? ru * body.torso_depth_ratio : ru;
    std::vector<cv::Point2f> pts;
    for (const glm::dvec3& c : {a, b}) {
      for (int k = 0; k < 720; ++k) {
        const double t = 2 * M_PI * k / 720;
        const glm::dvec2 q = cam.Project(c + ru * std::cos(t) * u + rv * std::sin(t) * v);
        pts.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
      }
    }
    std::vector<cv::Point2f> hull;
    cv::convexHull(pts, hull);
    // Sample at pixel centres (x + 0.5, y + 0.5), the renderer's mask convention; fillConvexPoly
    // would instead include every pixel the outline touches.
    const cv::Rect box = cv::boundingRect(hull) & cv::Rect(0, 0, cam.width_px, cam.height_px);
    cv::Mat m = cv::Mat::zeros(cam.height_px, cam.width_px, CV_8U);
    for (int y = box.y; y < box.y + box.height; ++y) {
      for (int x = box.x; x < box.x + box.width; ++x) {
        if (cv::pointPolygonTest(hull, cv::Point2f(x + 0.5f, y + 0.5f), false) >= 0) {
          m.at<uint8_t>(y, x) = 255;
        }
      }
    }
    out.push_back(m);
  }
  return out;
}

cv::Mat AsMat(const ImageGray8& g) {
  return cv::Mat(g.height, g.width, CV_8U, const_cast<uint8_t*>(g.pixels.data())).clone();
}

double IoU(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat i, u;
  cv::bitwise_and(a, b, i);
  cv::bitwise_or(a, b, u);
  return static_cast<double>(cv::countNonZero(i)) / std::max(1, cv::countNonZero(u));
}

TEST(RenderFrame, OrthographicSilhouetteMatchesAnalyticRasterisation) {
  for (double az : {0.0, 60.0, 90.0, 200.0}) {
    CameraOptions co;
    co.azimuth_deg = az;
    co.fill = 0.9;
    FrameRenderOptions fo;
    RenderSetup s = MakeSetup(co, fo);
    RenderedFrame f;
    ASSERT_TRUE(s.renderer->Render(TestPose(), 0, &f).ok());
    const SkeletonPose cp = CameraFromWorldPose(TestPose(), s.rig.camera);
    cv::Mat analytic = cv::Mat::zeros(co.height_px, co.width_px, CV_8U);
    for (const cv::Mat& m : AnalyticFootprints(f.truth, s.body, s.rig.camera, cp)) {
      cv::bitwise_or(analytic, m, analytic);
    }
    const double iou = IoU(AsMat(f.mask), analytic);
    EXPECT_GE(iou, 0.99) << "azimuth " << az;
    EXPECT_GT(cv::countNonZero(analytic), 5000) << "azimuth " << az;
  }
}

TEST(RenderFrame, PartLabelsMatchSegmentFootprints) {
  CameraOptions co;
  co.azimuth_deg = 0.0;
  co.fill = 0.9;
  FrameRenderOptions fo;
  RenderSetup s = MakeSetup(co, fo);
  RenderedFrame f;
  ASSERT_TRUE(s.renderer->Render(TestPose(), 0, &f).ok());
  const SkeletonPose cp = CameraFromWorldPose(TestPose(), s.rig.camera);
  const auto feet = AnalyticFootprints(f.truth, s.body, s.rig.camera, cp);
  // Every labelled pixel lies in its segment's analytic footprint (up to the rasteriser's edge
  // pixels), and mask == (label > 0).
  std::array<int, kNumSegments> labelled{}, inside{};
  for (int y = 0; y < co.height_px; ++y) {
    for (int x = 0; x < co.width_px; ++x) {
      const int label = f.parts.at(x, y);
      ASSERT_EQ(f.mask.at(x, y), label > 0 ? 255 : 0);
      ASSERT_LE(label, kNumSegments);
      if (label == 0) continue;
      ++labelled[label - 1];
      if (feet[label - 1].at<uint8_t>(y, x)) ++inside[label - 1];
    }
  }
  for (int i = 0; i < kNumSegments; ++i) {
    ASSERT_GT(labelled[i], 0) << SegmentName(SegmentAt(i));
    EXPECT_GE(static_cast<double>(inside[i]) / labelled[i], 0.97) << SegmentName(SegmentAt(i));
  }
  // The head is in front of nothing and behind nothing from the front: fully visible.
  const int head_area = cv::countNonZero(feet[Index(Segment::kHead)]);
  EXPECT_NEAR(static_cast<double>(labelled[Index(Segment::kHead)]) / head_area, 1.0, 0.04);
  EXPECT_GE(f.truth.segments[Index(Segment::kHead)].visible_fraction, 0.99);
  // The torso is partly hidden by the forward-reaching left lower arm.
  EXPECT_LT(f.truth.segments[Index(Segment::kTorso)].visible_fraction, 0.999);
  for (const SegmentTruth& st : f.truth.segments) {
    EXPECT_GE(st.visible_fraction, 0.0);
    EXPECT_LE(st.visible_fraction, 1.0);
  }
}

// A pose whose joints are known on paper: standing upright facing +z (the camera at azimuth 0
// sits on +z, so the camera frame is the world frame shifted), the arms hanging straight down,
// the left leg lifted straight forward (toward the camera) and the right lower arm pointing
// straight back (away from it). Table 1 body of 1.75 m: head 0.25, torso 0.52, upper arm 0.25,
// lower arm 0.35, upper leg 0.46, lower leg 0.52; torso width 0.40, upper arm 0.10, upper leg
// 0.20, so the shoulders sit 0.15 and the hips 0.10 to each side.
SkeletonPose PaperPose() {
  SkeletonPose p;
  p.pelvis = glm::dvec3(0.0, 1.0, 0.0);
  for (auto& d : p.direction) d = glm::dvec3(0, -1, 0);
  p.direction[Index(Segment::kTorso)] = glm::dvec3(0, 1, 0);
  p.direction[Index(Segment::kHead)] = glm::dvec3(0, 1, 0);
  p.direction[Index(Segment::kLeftUpperLeg)] = glm::dvec3(0, 0, 1);
  p.direction[Index(Segment::kRightLowerArm)] = glm::dvec3(0, 0, -1);
  p.torso_left = glm::dvec3(1, 0, 0);
  return p;
}

// The world joints of PaperPose, written out by hand (not through ForwardKinematics).
std::array<glm::dvec3, kNumJoints> PaperJoints() {
  std::array<glm::dvec3, kNumJoints> j{};
  auto at = [&](Joint joint, double x, double y, double z) { j[Index(joint)] = {x, y, z}; };
  at(Joint::kPelvis, 0.0, 1.0, 0.0);
  at(Joint::kNeck, 0.0, 1.52, 0.0);
  at(Joint::kHeadTop, 0.0, 1.77, 0.0);
  at(Joint::kLeftShoulder, 0.15, 1.52, 0.0);
  at(Joint::kRightShoulder, -0.15, 1.52, 0.0);
  at(Joint::kLeftElbow, 0.15, 1.27, 0.0);
  at(Joint::kRightElbow, -0.15, 1.27, 0.0);
  at(Joint::kLeftWrist, 0.15, 0.92, 0.0);
  at(Joint::kRightWrist, -0.15, 1.27, -0.35);
  at(Joint::kLeftHip, 0.10, 1.0, 0.0);
  at(Joint::kRightHip, -0.10, 1.0, 0.0);
  at(Joint::kLeftKnee, 0.10, 1.0, 0.46);
  at(Joint::kRightKnee, -0.10, 0.54, 0.0);
  at(Joint::kLeftAnkle, 0.10, 0.48, 0.46);
  at(Joint::kRightAnkle, -0.10, 0.02, 0.0);
  return j;
}

TEST(RenderFrame, Joints2dAreProjectionsOfAHandBuiltPose) {
  const std::array<glm::dvec3, kNumJoints> world = PaperJoints();
  for (CameraType type : {CameraType::kOrthographic, CameraType::kPerspective}) {
    CameraOptions co;
    co.type = type;
    co.azimuth_deg = 0.0;
    RenderSetup s = MakeSetup(co, FrameRenderOptions(), {PaperPose()});
    RenderedFrame f;
    ASSERT_TRUE(s.renderer->Render(PaperPose(), 0, &f).ok());
    const Camera& cam = s.rig.camera;
    // Azimuth 0: the camera looks along -z from the rig's position, with world axes.
    const glm::dvec3 centre = s.rig.position_world;
    for (int j = 0; j < kNumJoints; ++j) {
      const glm::dvec3 c = world[j] - centre;
      EXPECT_NEAR(glm::length(f.truth.joints3d[j] - c), 0.0, 1e-9) << JointName(JointAt(j));
      glm::dvec2 expected;
      if (type == CameraType::kOrthographic) {
        // u = s X, v = -s Y around the projection of the camera-frame origin.
        expected = cam.principal_px + cam.scale_px_per_m * glm::dvec2(c.x, -c.y);
      } else {
        // Pinhole: f X / depth, with depth = -Z in front of the camera.
        expected = cam.principal_px + cam.focal_px / -c.z * glm::dvec2(c.x, -c.y);
      }
      EXPECT_NEAR(f.truth.joints2d[j].x, expected.x, 1e-9) << JointName(JointAt(j));
      EXPECT_NEAR(f.truth.joints2d[j].y, expected.y, 1e-9) << JointName(JointAt(j));
    }
    // Facing the camera, the performer's left hand is on the image's right.
    EXPECT_GT(f.truth.joints2d[Index(Joint::kLeftWrist)].x,
              f.truth.joints2d[Index(Joint::kRightWrist)].x);
    if (type == CameraType::kOrthographic) {
      EXPECT_DOUBLE_EQ(f.truth.scale, cam.scale_px_per_m);
      // The lifted thigh points at the camera: it projects to a point.
      EXPECT_NEAR(f.truth.segments[Index(Segment::kLeftUpperLeg)].foreshortening, 0.0, 1e-9);
    }
  }
}

TEST(RenderFrame, NearerEndOfAHandBuiltPose) {
  // PaperPose's left thigh points toward a camera in front and its right forearm away from it;
  // behind the performer both flip. Every other segment is side-on to the camera.
  for (double az : {0.0, 180.0}) {
    for (CameraType type : {CameraType::kOrthographic, CameraType::kPerspective}) {
      CameraOptions co;
      co.type = type;
      co.azimuth_deg = az;
      const RenderedFrame f = RenderOne(co, FrameRenderOptions(), PaperPose());
      const bool front = az == 0.0;
      EXPECT_EQ(f.truth.segments[Index(Segment::kLeftUpperLeg)].nearer_end,
                front ? NearerEnd::kDistal : NearerEnd::kProximal)
          << "azimuth " << az;
      EXPECT_EQ(f.truth.segments[Index(Segment::kRightLowerArm)].nearer_end,
                front ? NearerEnd::kProximal : NearerEnd::kDistal)
          << "azimuth " << az;
      if (type == CameraType::kOrthographic) {
        // Orthographic tilt: +90 toward the camera (core/pose.h), -90 away.
        EXPECT_NEAR(f.truth.params.tilt_deg(Segment::kLeftUpperLeg), front ? 90.0 : -90.0, 1e-6);
        EXPECT_NEAR(f.truth.params.tilt_deg(Segment::kRightLowerArm), front ? -90.0 : 90.0, 1e-6);
        EXPECT_NEAR(f.truth.params.tilt_deg(Segment::kLeftLowerLeg), 0.0, 1e-6);
      }
    }
  }
}

TEST(RenderFrame, OrthographicForeshorteningIsCosTilt) {
  CameraOptions co;
  co.azimuth_deg = 20.0;
  const RenderedFrame f = RenderOne(co, FrameRenderOptions());
  for (int i = 0; i < kNumSegments; ++i) {
    const Segment s = SegmentAt(i);
    if (s == Segment::kHead) continue;  // the head's tilt parameter is the torso's
    const double expected = std::cos(f.truth.params.tilt_deg(s) * M_PI / 180.0);
    EXPECT_NEAR(f.truth.segments[i].foreshortening, expected, 1e-9) << SegmentName(s);
    EXPECT_NEAR(f.truth.segments[i].angle_deg, f.truth.params.angle_deg(s), 1e-6) << SegmentName(s);
  }
}

TEST(RenderFrame, AzimuthConventionGivesDocumentedYaw) {
  struct Case {
    double azimuth, yaw;
    BodyOrientation orientation;
  };
  for (const Case& c : {Case{0.0, 0.0, BodyOrientation::kForwardRight},
                        Case{90.0, -90.0, BodyOrientation::kLeft},
                        Case{-90.0, 90.0, BodyOrientation::kRight},
                        Case{180.0, 180.0, BodyOrientation::kBackwardRight}}) {
    CameraOptions co;
    co.azimuth_deg = c.azimuth;
    const RenderedFrame f = RenderOne(co, FrameRenderOptions());
    // TestPose's torso leans 5.7 degrees forward, which shifts the yaw a little.
    EXPECT_NEAR(WrapDeg180(f.truth.params.torso_yaw_deg() - c.yaw), 0.0, 1.0)
        << "azimuth " << c.azimuth;
    EXPECT_EQ(f.truth.orientation, OrientationFromYaw(f.truth.params.torso_yaw_deg()));
    if (c.azimuth != 0.0 && c.azimuth != 180.0) {
      EXPECT_EQ(f.truth.orientation, c.orientation);
    }
  }
}

FrameRenderOptions NoisyOptions(uint64_t seed, int threads) {
  FrameRenderOptions fo;
  fo.noise_sigma = 4.0;
  fo.flicker = 0.1;
  fo.shadow = true;
  fo.supersampling = 2;
  fo.seed = seed;
  fo.threads = threads;
  return fo;
}

TEST(RenderFrame, SameSeedIsByteIdenticalAndSeedChangesNoise) {
  CameraOptions co;
  co.width_px = 320;
  co.height_px = 240;
  const RenderedFrame a = RenderOne(co, NoisyOptions(7, 0), TestPose(), 3);
  const RenderedFrame b = RenderOne(co, NoisyOptions(7, 0), TestPose(), 3);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.mask.pixels, b.mask.pixels);
  EXPECT_EQ(a.parts.pixels, b.parts.pixels);
  EXPECT_EQ(ToJsonLine(a.truth), ToJsonLine(b.truth));
  const RenderedFrame c = RenderOne(co, NoisyOptions(8, 0), TestPose(), 3);
  EXPECT_NE(a.image.pixels, c.image.pixels);
  EXPECT_EQ(a.mask.pixels, c.mask.pixels);  // noise never touches the ground truth
  // The frame index also feeds the noise.
  const RenderedFrame d = RenderOne(co, NoisyOptions(7, 0), TestPose(), 4);
  EXPECT_NE(a.image.pixels, d.image.pixels);
}

TEST(RenderFrame, OneAndTwoThreadsAreByteIdentical) {
  CameraOptions co;
  co.width_px = 320;
  co.height_px = 240;
  const RenderedFrame a = RenderOne(co, NoisyOptions(3, 1));
  const RenderedFrame b = RenderOne(co, NoisyOptions(3, 2));
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.parts.pixels, b.parts.pixels);
  EXPECT_EQ(ToJsonLine(a.truth), ToJsonLine(b.truth));
}

TEST(RenderFrame, BodyBoundsCullingDoesNotChangeTheImage) {
  CameraOptions co;
  co.width_px = 320;
  co.height_px = 240;
  FrameRenderOptions culled = NoisyOptions(5, 0);
  FrameRenderOptions full = culled;
  full.cull_to_body_bounds = false;
  const RenderedFrame a = RenderOne(co, culled);
  const RenderedFrame b = RenderOne(co, full);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.parts.pixels, b.parts.pixels);
  EXPECT_LT(a.primary_rays, b.primary_rays);
  EXPECT_EQ(b.primary_rays, int64_t{320} * 240 * 4);
}

TEST(RenderFrame, ShadowDarkensBackgroundOnlyAndNeverEntersTheMask) {
  CameraOptions co;
  co.width_px = 320;
  co.height_px = 240;
  FrameRenderOptions plain;
  FrameRenderOptions shadowed;
  shadowed.shadow = true;
  const RenderedFrame a = RenderOne(co, plain);
  const RenderedFrame b = RenderOne(co, shadowed);
  EXPECT_EQ(a.mask.pixels, b.mask.pixels);
  int darker = 0;
  for (size_t i = 0; i < a.mask.pixels.size(); ++i) {
    const bool changed = a.image.pixels[3 * i] != b.image.pixels[3 * i];
    if (a.mask.pixels[i]) {
      EXPECT_FALSE(changed);  // body pixels are shaded the same
    } else if (changed) {
      EXPECT_LT(b.image.pixels[3 * i], a.image.pixels[3 * i]);
      ++darker;
    }
  }
  EXPECT_GT(darker, 200);
}

TEST(RenderFrame, SupersamplingKeepsPixelCentreMasks) {
  CameraOptions co;
  co.width_px = 320;
  co.height_px = 240;
  FrameRenderOptions one, three;
  three.supersampling = 3;
  const RenderedFrame a = RenderOne(co, one);
  const RenderedFrame b = RenderOne(co, three);
  EXPECT_EQ(a.mask.pixels, b.mask.pixels);
  EXPECT_EQ(a.parts.pixels, b.parts.pixels);
  EXPECT_NE(a.image.pixels, b.image.pixels);  // edges are antialiased
}

TEST(RenderFrame, BadOptionsNameTheField) {
  auto expect_field = [](const Status& s, const std::string& field) {
    ASSERT_FALSE(s.ok()) << field;
    EXPECT_NE(s.message().find(field), std::string::npos) << s.message();
  };
  FrameRenderOptions fo;
  fo.noise_sigma = -1;
  expect_field(fo.Validate(), "render.noise");
  fo = {};
  fo.supersampling = 0;
  expect_field(fo.Validate(), "render.supersampling");
  fo = {};
  fo.flicker = 0.7;
  expect_field(fo.Validate(), "render.flicker");
  fo = {};
  fo.threads = -2;
  expect_field(fo.Validate(), "render.threads");
  CameraOptions co;
  co.fill = 0.0;
  expect_field(co.Validate(), "render.fill");
  co = {};
  co.width_px = 0;
  expect_field(co.Validate(), "render.size");
  co = {};
  co.distance_m = -3;
  expect_field(co.Validate(), "render.distance_m");
  // A perspective camera inside the performer's reach.
  co = {};
  co.type = CameraType::kPerspective;
  co.distance_m = 0.2;
  expect_field(MakeCameraRig({TestPose()}, Table1Body(), co).status(), "render.distance_m");
  // Empty clip, and a background of the wrong size.
  EXPECT_FALSE(MakeCameraRig({}, Table1Body(), CameraOptions()).ok());
  auto rig = MakeCameraRig({TestPose()}, Table1Body(), CameraOptions());
  ASSERT_TRUE(rig.ok());
  expect_field(
      FrameRenderer::Create(*rig, Table1Body(), ImageRgb8(10, 10), FrameRenderOptions()).status(),
      "background");
}

TEST(Background, MissingFileIsNamedAndProceduralIsSeeded) {
  auto missing = MakeBackground("data/backgrounds/no_such.jpg", 64, 48, 1);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("no_such.jpg"), std::string::npos);
  const ImageRgb8 a = ProceduralBackground(64, 48, 1);
  const ImageRgb8 b = ProceduralBackground(64, 48, 1);
  const ImageRgb8 c = ProceduralBackground(64, 48, 2);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, c.pixels);
  auto photo = MakeBackground("data/backgrounds/building.jpg", 200, 50, 1);
  ASSERT_TRUE(photo.ok()) << photo.status().message();
  EXPECT_EQ(photo->width, 200);
  EXPECT_EQ(photo->height, 50);
}

TEST(Background, ResizeToCoverCropsTheCentre) {
  ImageRgb8 src(4, 2);  // left half black, right half white
  for (int y = 0; y < 2; ++y) {
    for (int x = 2; x < 4; ++x) src.at(x, y)[0] = src.at(x, y)[1] = src.at(x, y)[2] = 255;
  }
  const ImageRgb8 out = ResizeToCover(src, 2, 2);  // scale 1, crop columns 1..2
  EXPECT_EQ(out.at(0, 0)[0], 0);
  EXPECT_EQ(out.at(1, 0)[0], 255);
}

}  // namespace
}  // namespace silmocap
