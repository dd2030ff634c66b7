// The static camera of a rendered clip (background subtraction, Sec. 3.2, needs it static), and
// the ground / backdrop planes that receive the cast shadow.
//
// World frame: y up, metres (motion clips, synth/motion_source.h). Azimuth convention: let f0 be
// the performer's initial facing direction, the horizontal part of forward = cross(torso_left,
// up) in the first frame. The camera sits at clip_centre + distance * Ry(azimuth) f0, where Ry is
// the counter-clockwise rotation about +y seen from above, and looks horizontally at the clip
// centre (the mean pelvis). So:
//   azimuth   0: the camera is in front; the performer faces the camera (torso yaw 0);
//   azimuth  90: the camera is at the performer's left side; the performer faces image left
//                (torso yaw -90);
//   azimuth -90: at the right side; the performer faces image right (yaw +90);
//   azimuth 180: behind; the performer shows the back (yaw 180).
// Camera frame as in core/pose.h: x right, y up (= world up, the camera is horizontal), z toward
// the camera.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/body_model.h"
#include "core/camera.h"
#include "core/pose.h"
#include "core/status.h"

namespace silmocap {

template <typename T>
class OptionTable;

struct CameraOptions {
  CameraType type = CameraType::kOrthographic;
  int width_px = 640;   // [32, 8192]
  int height_px = 480;  // [32, 8192]
  // Azimuth of the camera around the performer (degrees, [-360, 360]; see the file comment):
  // 0 = in front of the performer's initial facing direction, 90 = at the performer's left side
  // (the performer is seen in profile facing image left).
  double azimuth_deg = 90.0;
  // Distance from the clip's mean pelvis (m, (0.5, 1000]). For the orthographic camera it only
  // places the ray origins; for perspective it sets the viewpoint.
  double distance_m = 8.0;
  // Perspective only: camera height above the ground plane (m, [-100, 100]).
  double height_m = 1.0;
  // Perspective only: focal length (pixels, [0, 1e6]; 0 = fit the clip's extent into `fill`).
  double focal_px = 0.0;
  // Fraction of the frame the clip's extent (all frames, plus the body's radius) fills at most,
  // (0, 1]. The extent is centred, so the feet stay above the bottom edge.
  double fill = 0.8;
  // Checks every field against CameraOptionsTable() ("render.<key> = ...").
  Status Validate() const;
};
// The camera's render.* keys: render.camera, render.size, render.azimuth_deg, render.distance_m,
// render.camera_height_m, render.focal_px, render.fill (core/option_table.h).
const OptionTable<CameraOptions>& CameraOptionsTable();

struct CameraRig {
  Camera camera;
  glm::dvec3 facing_world{0.0, 0.0, 1.0};  // f0 (unit, horizontal)
  glm::dvec3 position_world{0.0};          // camera centre (m)
  // Ground plane: the clip's lowest ankle height minus the lower-leg radius (world y, m), and the
  // same plane in the camera frame (y_camera = ground_y_camera_m).
  double ground_y_world_m = 0.0;
  double ground_y_camera_m = 0.0;
  // A vertical backdrop facing the camera, 0.5 m behind the clip's farthest point (camera-frame
  // z, m). The orthographic camera is horizontal, so its rays never reach the ground plane; the
  // backdrop is where its shadows fall.
  double backdrop_z_camera_m = -10.0;
};

// Fits the camera to the whole clip (`world_poses`, all frames, joints by ForwardKinematics with
// `body`). Errors: empty clip, a first frame without a horizontal facing direction, invalid
// options, or a perspective camera that some joint does not lie in front of.
StatusOr<CameraRig> MakeCameraRig(const std::vector<SkeletonPose>& world_poses,
                                  const BodyDimensions& body,
                                  const CameraOptions& options);

}  // namespace silmocap
