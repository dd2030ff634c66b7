// A limb chain's image angles over a whole clip, chosen jointly (beyond the paper, which fits
// every frame alone, Algorithms 1-4). Per frame, every pair of (upper, lower) image angles on a
// grid is scored against the silhouette with the rest of the body in place (the paper's
// similarity S) and against the interior edges (solver/sequence/edge_support.h); between frames,
// each degree a segment turns costs. A Viterbi pass picks the clip's best path, so an arm that is
// hidden for a few frames is carried across them by the frames on either side, and an arm that
// the silhouette shows only now and then is not lost in between. Where nothing shows the chain,
// a weak pull toward hanging decides (the rest pose of an arm).
//
// The transition cost is an L1 distance on the angle torus, so the minimum over the previous
// frame's states is a distance transform (Felzenszwalb and Huttenlocher's lower envelope, here
// with L1 and two sweeps per direction around the circle): O(states) per frame, not O(states^2).
#pragma once

#include <array>
#include <vector>

#include "core/body_model.h"
#include "core/image.h"
#include "core/pose2d.h"
#include "core/status.h"
#include "solver/evidence/part_evidence.h"
#include "solver/fit2d/normalized_silhouette.h"
#include "solver/sequence/pose_prior.h"

namespace silmocap {

template <typename T>
class OptionTable;

struct ChainViterbiOptions {
  // Angle bins over the circle per segment, [12, 120]: 10 degrees each by default; the tracked
  // fit refines within its window afterwards.
  int angle_bins = 36;
  // Weight of the interior edges' support, in units of S (a limb outline fully on edges), >= 0.
  double edge_weight = 0.03;
  // Cost of each degree a segment's image angle turns between frames, in units of S, >= 0: 0.0005
  // makes a 20 degree turn cost as much as 1% of S.
  double turn_cost_per_deg = 0.0005;
  // Cost of each degree a segment is away from hanging (along the torso, downward), in units of
  // S, >= 0: only decides where nothing else does.
  double rest_cost_per_deg = 0.0001;
  // The largest bend between the upper and lower segment on the image (degrees), [90, 180].
  double max_bend_deg = 150.0;
  // Weight of the pose prior (solver/sequence/pose_prior.h), in units of S per nat, >= 0: 0.005
  // lets a pose 10 times less likely than another win only by 1.2% of S more. Why small: the prior
  // decides between hypotheses the silhouette explains alike, not against the silhouette.
  double prior_weight = 0.005;
  // The 2D joint cues (core/joint_cues.h, paired onto the tracked limbs: cue_pairing.h): each
  // candidate's elbow and wrist against the cue points, a bounded robust cost (CueRobustCost,
  // 1 = a cue fully missed) times the cue's confidence times its source's weight, in units of S,
  // >= 0. A cue must outweigh the rest pull and the pose prior, which together cost ~0.03 of S
  // for a forearm raised across the chest (180 degrees from hanging), and the silhouette's few
  // percent where it is blind; bounded, so a wrong detection costs at most its weight.
  // keypoint_weight for a detector's keypoints (`solve --keypoints`; MediaPipe's confidences are
  // ~0.9), part_joint_weight for the part network's heatmap peaks (solver.sequence.part_evidence;
  // peak heights ~0.5-0.7). 0.2: on a dev salsa clip with both forearms across the chest (60_01,
  // frontal) the part network's peaks took the forearms' side-blind 2D error from 123 to 42
  // degrees, where 0.02 changed nothing and 0.1 reached 58 (docs/decisions.md).
  double keypoint_weight = 0.2;
  double part_joint_weight = 0.2;
  // The part network's map along each candidate limb: minus this weight times the mean, over
  // points along both segments' axes, of the probability that the point shows that segment
  // (either side's: the network's sides are as unsure as a detector's on this faceless body), in
  // units of S, >= 0. 0.15: a limb lying fully on its part beats one lying fully off it by 15%
  // of S, more than the silhouette's differences over the torso, where it is blind; chosen on the
  // dev suite between 0.05 and 0.15 (docs/decisions.md, 2026-12-24).
  double part_map_weight = 0.15;
  // The robust scale of the cue distances, a fraction of the standing height, (0, 1]: 0.05 is
  // about half a forearm, a detector's typical error on an unseen body.
  double cue_scale_height = 0.05;
  // Cues below this confidence are ignored, [0, 1]: MediaPipe's visibility falls below ~0.3 on
  // joints it guesses.
  double cue_min_confidence = 0.3;
  Status Validate() const;
};
// The solver.sequence.track.chain.* keys (core/option_table.h).
const OptionTable<ChainViterbiOptions>& ChainViterbiOptionsTable();

// A cue point of a chain joint: image pixels, and its weight (units of S at a full robust cost:
// the source's weight times the cue's confidence).
struct ChainPointCue {
  glm::dvec2 image_px{0.0};
  double weight = 0.0;
};

// One frame as the chain search sees it.
struct ChainFrame {
  const NormalizedSilhouette* silhouette = nullptr;  // null: no performer on the frame
  const ImageGray8* interior_edges = nullptr;        // may be null or empty
  // The frame's pose, image coordinates, model standing height pose.height_px; the chain's root
  // joint and foreshortening ratios are taken from it.
  Pose2d pose;
  // Cues of the chain's middle (elbow) and end (wrist) joints, on the chain's own limb; may be
  // empty. Their robust scale is ChainViterbiOptions::cue_scale_height times pose.height_px.
  std::vector<ChainPointCue> middle_cues;
  std::vector<ChainPointCue> end_cues;
  // The part network's evidence on the frame (may be null: no part-map term).
  const PartEvidence* parts = nullptr;
};

struct ChainAngles {
  double upper_deg = 0.0;  // image angles (core/pose2d.h), [0, 360)
  double lower_deg = 0.0;
};

// The chain (upper, lower)'s angles on every frame (frames without a performer keep their
// pose's). `drawn[i]` says whether segment i of the pose is drawn as the static rest of the body
// (the chain's own segments never are). `bitpacked` as Fit2dOptions::use_bitpacked. `prior`
// (may be null or empty: no prior) is the chain's pose prior, weighted by options.prior_weight.
std::vector<ChainAngles> TrackChain(const std::vector<ChainFrame>& frames,
                                    Segment upper,
                                    Segment lower,
                                    const std::array<bool, kNumSegments>& drawn,
                                    const BodyDimensions& body,
                                    bool bitpacked,
                                    const ChainViterbiOptions& options,
                                    const ChainPrior* prior = nullptr);

}  // namespace silmocap
