#include "solver/sequence/part_sides.h"

#include <algorithm>
#include <cmath>

namespace silmocap {
namespace {

// Samples along a segment, at the centres of equal stretches: the ends are left out, where a
// limb meets the torso or its other half and the map blends them.
constexpr int kSamplesPerSegment = 6;
// Peaks under this heat say nothing (PartEvidence: ~1 at a clear joint, ~0 for none).
constexpr double kMinPeakConfidence = 0.2;

int LabelOf(Segment s) { return Index(s) + 1; }

// Probability mass of the left and the right limb of a pair along one tracked segment.
struct SideMass {
  double left = 0.0;
  double right = 0.0;
};

void AddAlong(const PartEvidence& parts,
              const Pose2d& pose,
              Segment tracked,
              Segment left_upper,
              Segment left_lower,
              SideMass* mass) {
  const glm::dvec2 a = pose.joints_px[Index(ProximalJoint(tracked))];
  const glm::dvec2 b = pose.joints_px[Index(DistalJoint(tracked))];
  const int left_labels[2] = {LabelOf(left_upper), LabelOf(left_lower)};
  const int right_labels[2] = {LabelOf(MirrorSegment(left_upper)),
                               LabelOf(MirrorSegment(left_lower))};
  for (int i = 0; i < kSamplesPerSegment; ++i) {
    const double u = (i + 0.5) / kSamplesPerSegment;
    const glm::dvec2 p = a + (b - a) * u;
    for (int k = 0; k < 2; ++k) {
      mass->left += parts.PartProbability(left_labels[k], p);
      mass->right += parts.PartProbability(right_labels[k], p);
    }
  }
}

// (A's left mass - A's right mass) - (B's left - B's right), over all the mass: a pixel both
// tracked limbs cover adds the same to both and cancels.
double SideVote(const PartEvidence& parts,
                const Pose2d& pose,
                Segment left_upper,
                Segment left_lower) {
  SideMass a, b;
  for (Segment s : {left_upper, left_lower}) AddAlong(parts, pose, s, left_upper, left_lower, &a);
  for (Segment s : {MirrorSegment(left_upper), MirrorSegment(left_lower)}) {
    AddAlong(parts, pose, s, left_upper, left_lower, &b);
  }
  const double total = a.left + a.right + b.left + b.right;
  if (total <= 1e-9) return 0.0;
  // Scaled by how much of the samples the limbs' four classes hold at all (at most 1 per sample
  // point, probabilities summing to 1): a limb the network reads as torso or background says
  // little.
  const double samples = 4.0 * kSamplesPerSegment;
  const double presence = std::min(1.0, total / samples);
  return std::clamp(((a.left - a.right) - (b.left - b.right)) / total, -1.0, 1.0) * presence;
}

}  // namespace

PartSideEvidence MeasurePartSides(const PartEvidence& parts,
                                  const Pose2d& tracked,
                                  const BodyDimensions& body) {
  PartSideEvidence e;
  if (tracked.height_px <= 0.0 || body.Height() <= 0.0) return e;
  e.arms_a_left = SideVote(parts, tracked, Segment::kLeftUpperArm, Segment::kLeftLowerArm);
  e.legs_a_left = SideVote(parts, tracked, Segment::kLeftUpperLeg, Segment::kLeftLowerLeg);
  const double s = tracked.height_px / body.Height();
  double sum = 0.0, weight = 0.0;
  auto add = [&](Joint left, double offset_m) {
    if (offset_m <= 0.0) return;
    const JointPeak& l = parts.peaks[Index(left)];
    const JointPeak& r = parts.peaks[Index(MirrorJoint(left))];
    const double conf = std::min(std::min(l.confidence, r.confidence), 1.0);
    if (conf < kMinPeakConfidence) return;
    sum += conf * std::clamp((l.image_xy.x - r.image_xy.x) / (2.0 * offset_m * s), -1.0, 1.0);
    weight += 1.0;
  };
  add(Joint::kLeftShoulder, body.shoulder_offset_m);
  add(Joint::kLeftHip, body.hip_offset_m);
  if (weight > 0.0) e.facing = std::clamp(sum / weight, -1.0, 1.0);
  return e;
}

}  // namespace silmocap
