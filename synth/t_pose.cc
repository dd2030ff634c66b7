#include "synth/t_pose.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace silmocap {
namespace {

// Tolerance on every direction. A calibration T-pose is exact to a few degrees; walking, dancing
// or an A-pose (arms 30-45 deg below the horizontal) is far outside 25 deg.
constexpr double kToleranceDeg = 25.0;

// Unit vector from a to b, or zero when they coincide.
glm::dvec3 Direction(const glm::dvec3& a, const glm::dvec3& b) {
  const double len = glm::length(b - a);
  return len > 1e-12 ? (b - a) / len : glm::dvec3(0.0);
}

}  // namespace

bool IsTPose(const std::array<glm::dvec3, kNumJoints>& p) {
  const double min_cos = std::cos(kToleranceDeg * M_PI / 180.0);
  auto at = [&](Joint j) { return p[Index(j)]; };
  const glm::dvec3 up = Direction(at(Joint::kPelvis), at(Joint::kNeck));
  const glm::dvec3 left = Direction(at(Joint::kRightShoulder), at(Joint::kLeftShoulder));
  if (glm::length(up) == 0.0 || glm::length(left) == 0.0) return false;
  // Arms: both segments along the shoulder line, outwards (left arm to the left).
  const bool arms =
      glm::dot(Direction(at(Joint::kLeftShoulder), at(Joint::kLeftElbow)), left) > min_cos &&
      glm::dot(Direction(at(Joint::kLeftElbow), at(Joint::kLeftWrist)), left) > min_cos &&
      glm::dot(Direction(at(Joint::kRightShoulder), at(Joint::kRightElbow)), -left) > min_cos &&
      glm::dot(Direction(at(Joint::kRightElbow), at(Joint::kRightWrist)), -left) > min_cos;
  // Legs: straight down the torso axis.
  const bool legs =
      glm::dot(Direction(at(Joint::kLeftHip), at(Joint::kLeftKnee)), -up) > min_cos &&
      glm::dot(Direction(at(Joint::kLeftKnee), at(Joint::kLeftAnkle)), -up) > min_cos &&
      glm::dot(Direction(at(Joint::kRightHip), at(Joint::kRightKnee)), -up) > min_cos &&
      glm::dot(Direction(at(Joint::kRightKnee), at(Joint::kRightAnkle)), -up) > min_cos;
  return arms && legs;
}

}  // namespace silmocap
