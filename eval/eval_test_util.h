// Test helpers of the eval module: ground truth of a pose under a scaled orthographic camera
// (the paper's Eq. 4), without the renderer.
#pragma once

#include <cmath>

#include "core/body_model.h"
#include "core/frame_records.h"
#include "core/orientation.h"
#include "core/pose.h"

namespace silmocap::eval_test {

inline constexpr double kScale = 100.0;  // pixels per metre
inline constexpr double kCx = 320.0;
inline constexpr double kCy = 240.0;

inline glm::dvec2 ProjectOrtho(const glm::dvec3& p) {
  return {kCx + kScale * p.x, kCy - kScale * p.y};
}

// Upright standing pose: torso and head up, arms and legs down, everything in the image plane.
inline PoseParams StandingPose() {
  PoseParams p;
  p.set_pelvis({0.0, 0.0, -5.0});
  p.head_angle_deg() = 90.0;
  p.torso_angle_deg() = 90.0;
  for (Segment s : kLimbSegments) p.set_angle_deg(s, 270.0);
  return p;
}

// Truth for `params` (joints by FK, orthographic projection, segment angles, foreshortening and
// nearer ends from the 3D directions).
inline FrameTruth TruthOf(int frame, const PoseParams& params, const BodyDimensions& body) {
  FrameTruth t;
  t.frame = frame;
  t.params = params;
  t.joints3d = ForwardKinematics(params, body);
  for (int j = 0; j < kNumJoints; ++j) t.joints2d[j] = ProjectOrtho(t.joints3d[j]);
  for (int i = 0; i < kNumSegments; ++i) {
    const Segment s = SegmentAt(i);
    const glm::dvec3 d = t.joints3d[Index(DistalJoint(s))] - t.joints3d[Index(ProximalJoint(s))];
    double angle = 0.0, tilt = 0.0;
    AnglesFromDirection(d, &angle, &tilt);
    t.segments[i].angle_deg = angle;
    t.segments[i].foreshortening = std::cos(tilt * M_PI / 180.0);
    t.segments[i].nearer_end = d.z > 0.0 ? NearerEnd::kDistal : NearerEnd::kProximal;
  }
  t.orientation = OrientationFromYaw(params.torso_yaw_deg());
  t.scale = kScale;
  return t;
}

// A solved frame that reproduces the truth exactly.
inline SolvedFrame PerfectSolve(const FrameTruth& t, bool keyframe = true) {
  SolvedFrame f;
  f.frame = t.frame;
  f.status = keyframe ? FrameStatus::kOk : FrameStatus::kInterpolated;
  f.keyframe = keyframe;
  f.joints2d = t.joints2d;
  f.joints3d = t.joints3d;
  f.params = t.params;
  f.scale = t.scale;
  return f;
}

}  // namespace silmocap::eval_test
