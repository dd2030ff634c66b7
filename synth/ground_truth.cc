#include "synth/ground_truth.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace silmocap {

SkeletonPose CameraFromWorldPose(const SkeletonPose& world_pose, const Camera& camera) {
  SkeletonPose p;
  p.pelvis = camera.CameraFromWorld(world_pose.pelvis);
  for (int i = 0; i < kNumSegments; ++i) {
    p.direction[i] = camera.camera_from_world_rotation * world_pose.direction[i];
  }
  p.torso_left = camera.camera_from_world_rotation * world_pose.torso_left;
  return p;
}

FrameTruth ComputeFrameTruth(int frame,
                             const SkeletonPose& camera_pose,
                             const BodyDimensions& body,
                             const Camera& camera,
                             const CoverageCounts& coverage) {
  FrameTruth t;
  t.frame = frame;
  t.params = ToParams(camera_pose);
  t.joints3d = ForwardKinematics(camera_pose, body);
  for (int j = 0; j < kNumJoints; ++j) t.joints2d[j] = camera.Project(t.joints3d[j]);
  for (int i = 0; i < kNumSegments; ++i) {
    const Segment s = SegmentAt(i);
    const glm::dvec3& a3 = t.joints3d[Index(ProximalJoint(s))];
    const glm::dvec3& b3 = t.joints3d[Index(DistalJoint(s))];
    const glm::dvec2& a2 = t.joints2d[Index(ProximalJoint(s))];
    const glm::dvec2& b2 = t.joints2d[Index(DistalJoint(s))];
    SegmentTruth& st = t.segments[i];
    // Image y runs down; the angle convention has y up.
    double ang = std::atan2(-(b2.y - a2.y), b2.x - a2.x) * 180.0 / M_PI;
    if (ang < 0.0) ang += 360.0;
    if (ang >= 360.0) ang -= 360.0;
    st.angle_deg = ang;
    bool distal_nearer;
    if (camera.type == CameraType::kOrthographic) {
      distal_nearer = b3.z > a3.z;  // z toward the camera
    } else {
      distal_nearer = glm::length(b3) < glm::length(a3);  // camera centre at the origin
    }
    st.nearer_end = distal_nearer ? NearerEnd::kDistal : NearerEnd::kProximal;
    const double projected = glm::length(b2 - a2);
    const double expected = body.length(s) * camera.LocalScale(0.5 * (a3 + b3));
    st.foreshortening = expected > 0.0 ? std::clamp(projected / expected, 0.0, 1.0) : 0.0;
    st.visible_fraction =
        coverage.alone_px[i] > 0
            ? std::min(1.0, static_cast<double>(coverage.visible_px[i]) / coverage.alone_px[i])
            : 0.0;
  }
  t.orientation = OrientationFromYaw(t.params.torso_yaw_deg());
  t.scale = camera.LocalScale(t.joints3d[Index(Joint::kPelvis)]);
  return t;
}

}  // namespace silmocap
