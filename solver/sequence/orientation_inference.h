// The body's orientation and the sides of the limbs, inferred over a clip without the user
// (beyond the paper, whose user states the orientation class, Sec. 3.4).
//
// What a silhouette cannot tell. Reflecting the body through the image plane leaves its
// orthographic silhouette unchanged; the reflected body is a valid one that faces 180 - yaw,
// has its left and right limbs exchanged and every depth sign reversed (Lee and Chen 1985, and
// Sminchisescu and Triggs 2003 call these the kinematic flips; here the global one). So the
// torso's width tells |cos yaw| only, which way the performer travels and where a bent knee
// points tell the sign of sin yaw, and the front / back question is the same question as
// "which tracked arm (leg) is the left one". Two cues separate the mirror pair: where the two
// tracked limbs hang from (in a frontal view the left shoulder and hip are on the image side
// cos yaw says), and the occlusion order the image shows (the limb on the camera side covers
// the other; see solver/sequence/occlusion_evidence.h). A third holds through a perspective camera
// only (real video, and the perspective renders): a performer walking toward a camera that is
// above the feet grows about the horizon, so the feet move down the image, and people walk
// forward: feet moving down say cos yaw > 0, moving up cos yaw < 0. Through an orthographic
// camera, or for a performer moving in place, the feet stay on their line (see approach_*).
//
// Each frame's state is the torso yaw (one of `yaw_bins` bins over the circle) and, for the arms
// and for the legs, which tracked identity is the performer's left. A Viterbi pass over the clip
// picks the states with the least cost: per-frame cue costs, a cost per degree of yaw change and
// a cost for exchanging a pair's sides (a tracking error: the limbs themselves never change
// sides).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/orientation.h"
#include "core/status.h"

namespace silmocap {

template <typename T>
class OptionTable;

struct OrientationInferenceOptions {
  // Yaw bins over the circle, [8, 360]: 10 degrees each by default.
  int yaw_bins = 36;
  // Standard deviation of the measured torso width ratio (Sec. 3.4's horizontal
  // foreshortening), (0, 1]: arms over the torso widen it.
  double width_sigma = 0.12;
  // Weight of the direction of travel (the performer walks forward), >= 0 ...
  double travel_weight = 2.0;
  // ... at full weight from this pelvis speed on (standing heights per second), (0, 10].
  double travel_speed = 0.25;
  // Weight of the feet moving down or up the image (walking toward or away from a perspective
  // camera), >= 0 ...
  double approach_weight = 2.0;
  // ... silent below this speed of the foot line (standing heights / s), [0, 10]: a dance in
  // place moves it up to about 0.025 (paper_dance's truth, 90th percentile) ...
  double approach_min_rate = 0.03;
  // ... and at full weight from this speed, (approach_min_rate, 10]: a walk toward a camera 1 m
  // above the ground, 8 m from the walk's middle, moves it about 0.06-0.12.
  double approach_rate = 0.08;
  // How far on either side of a frame the speed looks (s), (0, 10]: half of it smooths the foot
  // line (a percentile over a stride's length), the other half spans the difference.
  double approach_window_s = 1.0;
  // Weight of the direction a bent knee points (forward), >= 0.
  double knee_weight = 1.0;
  // Weight of where the tracked limbs hang from (in a frontal view), >= 0.
  double attachment_weight = 2.0;
  // Weight of the occlusion order the image shows, >= 0.
  double occlusion_weight = 3.0;
  // Weight of the part network's sides along the tracked limbs (solver/sequence/part_sides.h;
  // only with solver.sequence.part_evidence), >= 0: like the occlusion order, a per-frame word on
  // which tracked limb is the left one, which the side switch cost then carries over the clip.
  // 4: chosen on the dev suite between 2 and 4 (docs/decisions.md, 2026-12-24).
  double part_side_weight = 4.0;
  // Weight of the part network's facing (its own left shoulder and hip against its right ones),
  // >= 0: the attachment cue with the network's sides, so as strong as attachment_weight.
  double part_facing_weight = 2.0;
  // Weight of the part network's orientation head (minus the log of the probability it gives
  // the state's class), >= 0: a learned reading of the whole crop, the face and the knees' bend
  // among it, which no hand-made cue here has. 3: chosen on the dev suite between 1 and 3.
  double part_orientation_weight = 3.0;
  // Cost per degree of yaw change between frames, >= 0: a body turns smoothly.
  double turn_cost_per_deg = 0.05;
  // Cost of exchanging a pair's sides between frames, >= 0.
  double side_switch_cost = 30.0;
  // Cost per frame of leaving the class the user last stated (UserInputs: a statement stays in
  // effect until restated), >= 0: soft, so that the image's evidence of a turn between two key
  // frames still wins; 0 makes a statement hold only on its own frame.
  double stated_hold_cost = 3.0;
  Status Validate() const;
};
// The solver.sequence.orientation.* keys (core/option_table.h).
const OptionTable<OrientationInferenceOptions>& OrientationInferenceOptionsTable();

// One frame's cues, as the sequence solver measures them. Sides: "A" is a pair's tracked
// identity labelled left in the tracked pose, "B" the one labelled right.
struct OrientationCues {
  bool usable = false;        // a performer was seen
  double width_ratio = -1.0;  // torso width / model width; < 0 = not measured
  double travel = 0.0;        // pelvis velocity along image x (standing heights / s)
  // Speed of the silhouette's foot line down the image (standing heights / s): > 0 while the
  // performer comes nearer a camera above the feet.
  double approach = 0.0;
  double knee_forward = 0.0;  // sum over the legs of the knees' offset toward image x, [-2, 2]
  // Image-x offset of A's root minus B's (shoulders, hips) over twice the model's root offset at
  // the frame's scale: +-1 in a frontal view, 0 in profile.
  double arms_attachment = 0.0;
  double legs_attachment = 0.0;
  // Occlusion evidence that A's arm (leg) is nearer the camera than B's, and that each arm is in
  // front of the torso, in [-1, 1] (0 = no evidence), from solver/sequence/occlusion_evidence.h.
  double arms_a_nearer = 0.0;
  double legs_a_nearer = 0.0;
  double arm_a_front_of_torso = 0.0;
  double arm_b_front_of_torso = 0.0;
  // The part network's evidence, in [-1, 1] (0 = none; solver/sequence/part_sides.h): that A's
  // arm (leg) is the performer's left, and cos(yaw) from its own left and right roots.
  double arms_a_left_parts = 0.0;
  double legs_a_left_parts = 0.0;
  double parts_facing = 0.0;
  // The network's probability of each orientation class (core/orientation.h's order); empty
  // without a model or one without the orientation head.
  std::optional<std::array<double, kNumOrientations>> parts_orientation;
};

// What the user stated about a frame: `orientation` on the frame itself (a hard constraint
// there), `held` the class last stated before it, still in effect (a soft one,
// stated_hold_cost).
struct OrientationConstraint {
  std::optional<BodyOrientation> orientation;
  std::optional<BodyOrientation> held;
};

struct OrientationEstimate {
  double yaw_deg = 0.0;  // torso yaw, (-180, 180] (core/pose.h)
  BodyOrientation orientation = BodyOrientation::kForwardLeft;
  bool arms_a_is_left = true;  // the tracked "left" arm is the performer's left
  bool legs_a_is_left = true;
};

// One estimate per frame (frames without cues take their neighbours' path). `torso_depth_ratio`
// is the model's (BodyDimensions). `constraints` may be empty or one per frame.
std::vector<OrientationEstimate> InferOrientation(
    const std::vector<OrientationCues>& cues,
    const std::vector<OrientationConstraint>& constraints,
    double torso_depth_ratio,
    const OrientationInferenceOptions& options);

}  // namespace silmocap
