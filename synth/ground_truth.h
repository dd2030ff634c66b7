// Per-frame ground truth of a rendered frame (core/frame_records.h FrameTruth).
#pragma once

#include <array>
#include <cstdint>

#include "core/body_model.h"
#include "core/camera.h"
#include "core/frame_records.h"
#include "core/pose.h"

namespace silmocap {

// A world-frame pose in the camera frame: the pelvis through Camera::CameraFromWorld, segment
// directions and torso_left rotated by camera_from_world_rotation.
SkeletonPose CameraFromWorldPose(const SkeletonPose& world_pose, const Camera& camera);

// Pixel counts of one frame, indexed by Segment: visible_px = pixels whose part label is the
// segment; alone_px = pixels the segment covers when drawn alone (same pixel-centre rays).
struct CoverageCounts {
  std::array<int64_t, kNumSegments> visible_px{};
  std::array<int64_t, kNumSegments> alone_px{};
};

// FrameTruth of `camera_pose` (camera frame, e.g. from CameraFromWorldPose):
//   params          ToParams(camera_pose)
//   joints3d        ForwardKinematics(camera_pose, body) (the rendered body)
//   joints2d        camera.Project(joints3d)
//   angle_deg       image-plane angle of the projected segment (0 = right, 90 = up, CCW)
//   nearer_end      orthographic: the end with larger camera z; perspective: the end nearer the
//                   camera centre
//   foreshortening  projected length / (true length * LocalScale(segment midpoint)), clamped to
//                   [0, 1] (perspective can exceed 1 by a hair off-axis)
//   visible_fraction visible_px / alone_px (0 when the part covers no pixel centre at all)
//   orientation     OrientationFromYaw(params.torso_yaw_deg())
//   scale           LocalScale(pelvis)
FrameTruth ComputeFrameTruth(int frame,
                             const SkeletonPose& camera_pose,
                             const BodyDimensions& body,
                             const Camera& camera,
                             const CoverageCounts& coverage);

}  // namespace silmocap
