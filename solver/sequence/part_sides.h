// The part network's word on the sides and the facing (issue 21, beyond the paper): evidence for
// the orientation pass (solver/sequence/orientation_inference.h) that the silhouette cannot give.
//
// The silhouette's mirror pair (a body and its reflection through the image plane) differ only
// in which tracked limb is the left one. The network was trained on the renderer's labels, where
// the left forearm is a different class from the right one; the face and the way the knees bend
// let it tell the front from the back, which is the same question. Two readings of it:
//  - sides: along each tracked limb, the network's left-part probability against its right-part
//    one; where the two limbs overlap, the same pixels vote for both and cancel;
//  - facing: the network's own left shoulder and hip against its right ones along image x, which
//    is the attachment cue (the performer's left root lies cos(yaw) times its offset along image
//    x from the torso axis) with the sides the network gives rather than the tracker's.
#pragma once

#include "core/body_model.h"
#include "core/pose2d.h"
#include "solver/evidence/part_evidence.h"

namespace silmocap {

struct PartSideEvidence {
  // That the tracked arm (leg) labelled left in the tracked pose is the performer's left, in
  // [-1, 1]: +1 = every sampled probability says so, 0 = no evidence (or the limbs overlap).
  double arms_a_left = 0.0;
  double legs_a_left = 0.0;
  // The network's left shoulder and hip minus its right ones along image x, over twice the
  // model's root offset at the pose's scale, confidence-weighted, in [-1, 1]: cos(yaw) in a
  // frontal view, 0 in profile or without confident peaks.
  double facing = 0.0;
};

// `tracked` in image pixels with its standing height in height_px (the tracker's pose: its
// "left" limbs are the tracked identities, not yet the performer's); `body` the model's
// dimensions. No evidence when the pose has no height.
PartSideEvidence MeasurePartSides(const PartEvidence& parts,
                                  const Pose2d& tracked,
                                  const BodyDimensions& body);

}  // namespace silmocap
