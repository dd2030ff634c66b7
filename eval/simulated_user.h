// The simulated user (answers from ground truth what the paper asks of a person, Sec. 3.4 and 4)
// and the Taylor-style manual baseline (Taylor 2000, the paper's [26]: the person clicks every
// joint on every key frame). Both count their inputs the way the paper does in Sec. 4; the
// counting rules are documented in simulated_user.cc and decide the headline number
// ("60 vs 290" for the walk).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/body_model.h"
#include "core/frame_records.h"
#include "core/pose2d.h"
#include "core/status.h"
#include "core/user_inputs.h"

namespace silmocap {

// Number of user inputs by kind.
struct InputCounts {
  int orientation = 0;  // body orientation statements (Sec. 3.4)
  int directions = 0;   // foreshortening-direction statements
  int joints = 0;       // 2D joint positions given by the user (occluded joints / clicks)
  // The headline count. For the simulated user of our method: orientation + directions + joints
  // (the paper's 52 + 1 + 7 = 60). For the Taylor baseline: joints + directions only (the
  // paper's 17 x 14 + 52 = 290 has no orientation term); its orientation statements are still
  // counted in `orientation` but not added here.
  int total = 0;
};

struct SimulatedUserOptions {
  // A segment "needs" a foreshortening direction when its true foreshortening (projected length
  // / true length at the local scale, FrameTruth::segments) is below this. Range (0, 1].
  double foreshortening_threshold = 0.99;
  // An automatic 2D joint is corrected when it is further from the truth than this fraction of
  // the reference segment's length on the image (true length * FrameTruth::scale). Range > 0.
  double occlusion_tolerance = 0.10;
  Status Validate() const;
};

// The segment whose true image length sets a joint's correction tolerance (rule 3 of
// simulated_user.cc): the segment ending at the joint; for the shoulders and hips, which end
// none, the segment starting there.
Segment CorrectionReferenceSegment(Joint j);

// The user of our method, with occluded-joint corrections. `keyframes` are FrameTruth::frame
// values (strictly increasing, each present in `truth`); `automatic_performer_sided[k]` is the
// solver's automatic 2D pose of keyframes[k], relabelled to performer sides (image_sided =
// false). Joints that are non-finite count as off (and are corrected). `counts` may be null.
StatusOr<UserInputs> SimulateUser(const std::vector<FrameTruth>& truth,
                                  const std::vector<int>& keyframes,
                                  const std::vector<Pose2d>& automatic_performer_sided,
                                  const BodyDimensions& true_body,
                                  const SimulatedUserOptions& options,
                                  InputCounts* counts);

// The same user giving only orientation and directions (the "automatic 2D only" variant).
StatusOr<UserInputs> SimulateUserWithoutCorrections(const std::vector<FrameTruth>& truth,
                                                    const std::vector<int>& keyframes,
                                                    const SimulatedUserOptions& options,
                                                    InputCounts* counts);

struct TaylorClickOptions {
  // Standard deviation of the Gaussian click noise, per image axis (pixels). Range >= 0.
  double click_noise_px = 2.0;
  // Seed of the click noise (std::mt19937_64 with our own Box-Muller, so the noise is the same
  // on every platform).
  uint64_t seed = 1;
  // Same rule as SimulatedUserOptions::foreshortening_threshold. Range (0, 1].
  double foreshortening_threshold = 0.99;
  Status Validate() const;
};

struct TaylorClicks {
  // Per key frame (same order as `keyframes`): performer-sided (image_sided = false) 2D pose
  // with the 14 clicked joints, the pelvis at the midpoint of the clicked hips, segment angles
  // and foreshortening ratios measured from the clicks, torso_width_ratio = -1 and height_px =
  // FrameTruth::scale * true body height.
  std::vector<Pose2d> poses;
  // Orientation and direction statements (the clicked joints are in `poses`, not here).
  UserInputs inputs;
  InputCounts counts;  // joints = 14 x key frames; total = joints + directions (see InputCounts)
};

// The Taylor-style manual baseline's user.
StatusOr<TaylorClicks> SimulateTaylorClicks(const std::vector<FrameTruth>& truth,
                                            const std::vector<int>& keyframes,
                                            const BodyDimensions& true_body,
                                            const TaylorClickOptions& options);

// Standard normal samples from std::mt19937_64 by Box-Muller (deterministic across standard
// libraries, unlike std::normal_distribution). Exposed for tests.
class GaussianSampler {
 public:
  explicit GaussianSampler(uint64_t seed) : engine_(seed) {}
  double Next();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace silmocap
