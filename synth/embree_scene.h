// The body as Embree geometry: the 10 segments of the paper's model (Sec. 3.1, Fig. 2) as capped
// cylinders, the torso with an elliptic cross-section (BodyDimensions::torso_depth_ratio).
//
// Every rtc* call of silmocap lives in embree_scene.cc (HOUSE_STYLE.md). The cylinders are Embree
// user geometry (RTC_GEOMETRY_TYPE_USER) with an analytic ray / capped elliptic cylinder test:
// Embree's flat-capped cone curves only have round cross-sections, and the flattened torso is what
// gives Sec. 3.4's horizontal foreshortening, so we need our own primitive. The scene is rebuilt
// per frame (10 primitives: the BVH build is microseconds).
#pragma once

#include <array>
#include <memory>

#include <glm/vec3.hpp>

#include "core/body_model.h"
#include "core/pose.h"
#include "core/status.h"

namespace silmocap {

// One segment as a capped cylinder with an elliptic cross-section, in any frame (the renderer
// uses the camera frame). Points: base + z * axis + x * u_radius_m * u_axis + y * v_radius_m *
// v_axis with x^2 + y^2 <= 1 and z in [0, length_m].
struct CylinderShape {
  glm::dvec3 base{0.0};              // centre of the proximal cap (m)
  glm::dvec3 axis{0.0, 1.0, 0.0};    // unit, proximal -> distal
  double length_m = 0.0;             // > 0
  glm::dvec3 u_axis{1.0, 0.0, 0.0};  // unit, perpendicular to axis
  glm::dvec3 v_axis{0.0, 0.0, 1.0};  // unit, perpendicular to axis and u_axis
  double u_radius_m = 0.0;           // semi-axis along u_axis (m), > 0
  double v_radius_m = 0.0;           // semi-axis along v_axis (m), > 0

  glm::dvec3 tip() const { return base + length_m * axis; }
  // Axis-aligned bounds (exact for the two end ellipses, hence for the whole cylinder).
  void Bounds(glm::dvec3* lo, glm::dvec3* hi) const;
};

// The 10 cylinders of `pose` (any frame; joints by ForwardKinematics with `body`), indexed by
// Segment. Each runs from ProximalJoint to DistalJoint. Limbs and head are round with diameter
// body.diameter(s). The torso's u axis is torso_left (made perpendicular to the torso direction)
// with semi-axis width / 2; its v axis is cross(torso_left, torso_dir) (the performer's front,
// matching forward = cross(torso_left, up) of synth/camera_rig.h) with semi-axis torso_depth_ratio
// * width / 2.
std::array<CylinderShape, kNumSegments> BodyCylinders(const SkeletonPose& pose,
                                                      const BodyDimensions& body);

// Analytic nearest intersection of the ray origin + t * direction, t in (t_min, t_max), with a
// capped cylinder. On a hit sets *t and the outward unit *normal and returns true. `direction`
// need not be unit (t is in its units). Rays starting inside the cylinder report no hit.
bool IntersectCylinder(const CylinderShape& shape,
                       const glm::dvec3& origin,
                       const glm::dvec3& direction,
                       double t_min,
                       double t_max,
                       double* t,
                       glm::dvec3* normal);

// Result of a scene query: segment = Segment index or -1 for a miss.
struct SceneHit {
  int segment = -1;
  double t = 0.0;          // ray parameter of the hit (m along a unit direction)
  glm::dvec3 normal{0.0};  // outward unit normal at the hit
};

// An Embree device and the body scene. Create once, Build per frame, then query from any number
// of threads (queries are const and thread-safe after Build).
class EmbreeScene {
 public:
  // Creates the Embree device and registers its error callback; device errors become Status.
  static StatusOr<std::unique_ptr<EmbreeScene>> Create();
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Replaces the scene with these cylinders (a fresh Embree scene: "rebuilt per frame"). Shapes
  // with non-positive length or radius are rejected (kInvalidArgument naming the segment).
  Status Build(const std::array<CylinderShape, kNumSegments>& shapes);

  // Nearest hit along origin + t * direction (direction unit), t in (0, t_max).
  SceneHit Intersect(const glm::dvec3& origin,
                     const glm::dvec3& direction,
                     double t_max = 1e30) const;
  // Intersect for up to 8 rays at once (an Embree ray packet; same results as Intersect).
  void Intersect8(const glm::dvec3* origins,
                  const glm::dvec3* directions,
                  int count,
                  SceneHit* hits) const;
  // True when anything lies along origin + t * direction, t in (t_min, t_max).
  bool Occluded(const glm::dvec3& origin,
                const glm::dvec3& direction,
                double t_min,
                double t_max = 1e30) const;

 private:
  struct Impl;
  explicit EmbreeScene(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace silmocap
