// 3D pose from a 2D pose (Sec. 3.4, Eqs. 4-5; Taylor 2000): scaled orthographic lifting with the
// user's orientation and foreshortening directions.
#pragma once

#include <array>

#include "core/body_model.h"
#include "core/frame_records.h"
#include "core/pose.h"
#include "core/pose2d.h"
#include "core/status.h"
#include "core/user_inputs.h"

namespace silmocap {

enum class ScaleSource {
  kObservedHeight,  // s = Pose2d::height_px / model height (the paper, Sec. 3.4.1)
  kTaylorMinimum,   // Taylor's bound: the smallest s for which every segment's dZ is real
};

struct Lift3dOptions {
  // The model the solver assumes (Table 1 by default; height in metres).
  BodyDimensions body = Table1Body(1.75);
  ScaleSource scale_source = ScaleSource::kObservedHeight;
  Status Validate() const;
};

struct Lift3dResult {
  PoseParams params;                               // camera frame; pelvis at depth 0
  std::array<glm::dvec3, kNumJoints> joints3d{};  // forward kinematics of params
  std::array<glm::dvec2, kNumJoints> joints2d{};  // performer-sided image joints used
  double scale = 0.0;                              // s (pixels per metre)
  // Segments whose projected length exceeded the model length (noise): dZ clamped to 0.
  std::array<bool, kNumSegments> clamped{};
};

// `inputs` are the user inputs in effect at this frame (orientation, directions, and joint
// overrides, which replace the corresponding 2D joints before lifting).
StatusOr<Lift3dResult> LiftTo3d(const Pose2d& pose2d, const EffectiveInputs& inputs,
                                const Lift3dOptions& options);

}  // namespace silmocap
