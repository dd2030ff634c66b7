// T-pose detection for motion sources. Many BVH files (the CMU
// MotionBuilder-friendly release, Mixamo exports) start with a T-pose calibration frame that
// is not part of the motion; rendering it gives one frame of a performer with outstretched arms.
// LoadMotionClip detects it and says so; the frame range (--frames) decides whether it stays.
#pragma once

#include <array>

#include <glm/vec3.hpp>

#include "core/body_model.h"

namespace silmocap {

// True when the model joints (any units, any up axis) form a T-pose: both arms straight and
// along the line through the shoulders, pointing away from the body, and both legs straight
// along the torso axis, below the pelvis. Each of these directions may be off by up to 25 deg.
bool IsTPose(const std::array<glm::dvec3, kNumJoints>& joints);

}  // namespace silmocap
