// Accuracy metrics of a solved sequence against the renderer's ground truth.
// Uses core types only, so any method (ours, ours without corrections, the Taylor baseline) is
// scored the same way.
//
// Conventions.
//  * "% of height" is relative to the TRUE body's standing height (BodyDimensions::Height() of
//    the rendered body) in the same units: metres for 3D, and for 2D the height on the image,
//    i.e. Height() * FrameTruth::scale pixels of that frame.
//  * Frames are matched by FrameTruth::frame == SolvedFrame::frame.
//  * Misses. A truth frame whose solved frame has status "no_performer" or "failed", or has no
//    solved frame at all, is a miss: it contributes no value to any error statistic (2D or 3D),
//    but it stays in the PCK denominator with all its joints counted as incorrect, so PCK drops
//    by the missed fraction. The number of misses is reported (`missed_frames`, `miss_rate`).
//  * Side labels of SolvedFrame are the performer's (the 3D lift relabels them); a labelling
//    mistake shows up in the left/right swap rate.
//  * A statistic with no samples is NaN (the harness writes it as JSON null).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/body_model.h"
#include "core/frame_records.h"
#include "core/image.h"
#include "core/status.h"
#include "eval/simulated_user.h"

namespace silmocap {

// Summary of a sample: mean, median and 95th percentile (linear interpolation between order
// statistics, i.e. numpy's default). NaN fields when count == 0.
struct ErrorStats {
  double mean = 0.0;
  double median = 0.0;
  double p95 = 0.0;
  int count = 0;
};
ErrorStats ComputeErrorStats(std::vector<double> values);

// Pixel-wise comparison of two binary masks (non-zero = foreground).
struct MaskScores {
  int64_t true_positive = 0;
  int64_t false_positive = 0;
  int64_t false_negative = 0;
  // Both masks empty -> all four are 1. Otherwise: precision = TP / (TP + FP) (0 when the
  // estimate is empty), recall = TP / (TP + FN) (0 when the truth is empty, i.e. everything
  // estimated is wrong), IoU = TP / (TP + FP + FN), F = 2PR / (P + R) (0 when P + R = 0).
  double iou = 0.0;
  double precision = 0.0;
  double recall = 0.0;
  double f_measure = 0.0;
};
// Error when the sizes differ or a pixel buffer does not match its width * height.
StatusOr<MaskScores> CompareMasks(const ImageGray8& estimated, const ImageGray8& truth);

struct MetricsOptions {
  // Depth-direction errors are counted only on segments whose TRUE foreshortening is below this
  // (a nearly parallel segment has no meaningful nearer end), and never on the head (it has no
  // direction of its own). Range (0, 1]. `run` sets it to the user's direction rule
  // (user.foreshortening_threshold), so depth_dir_error_rate is the depth-sign error
  // rate: segments that need a direction by the rule and whose sign is wrong.
  double foreshortening_threshold = 0.99;
  // A frame violates the joint limits (core/joint_limits.h) when a joint lies more than this
  // outside its range (degrees, [0, 90]): the lift's own rounding must not count.
  double joint_limit_tolerance_deg = 1.0;
  // In-plane angle errors are skipped for a segment shorter than this on the image, in the
  // truth or the estimate (its angle is undefined). Pixels, range >= 0.
  double min_segment_px = 2.0;
  Status Validate() const;
};

struct SegmentMetrics {
  // 2D error of the segment's distal joint (the joint the segment places), % of image height.
  ErrorStats joint2d_err_pct_height;
  ErrorStats angle2d_err_deg;  // wrapped |estimated - true| image-plane angle, in [0, 180]
  ErrorStats mpjae_deg;        // angle between true and estimated 3D directions, in [0, 180]
  int depth_dir_count = 0;     // frames where the truth is noticeably foreshortened
  int depth_dir_errors = 0;
  double depth_dir_error_rate = 0.0;  // errors / count (NaN when count == 0)
};

// Metrics over one set of frames (all frames, or key frames only).
struct SubsetMetrics {
  int frames = 0;         // truth frames in the subset
  int scored_frames = 0;  // frames with a usable estimate
  int missed_frames = 0;  // "no_performer" / "failed" / missing (see the file comment)
  int no_performer_frames = 0;
  double miss_rate = 0.0;             // missed / frames
  ErrorStats joint2d_err_px;          // per frame-joint, all 15 joints
  ErrorStats joint2d_err_pct_height;  // same, in % of the height on the image
  double pck_005 = 0.0;  // fraction of frame-joints within 5% of the image height (misses: wrong)
  double pck_010 = 0.0;  // same at 10%
  ErrorStats angle2d_err_deg;      // per frame-segment, all 10 segments
  ErrorStats mpjae_deg;            // per frame-segment
  ErrorStats pa_mpjpe_pct_height;  // per frame: mean joint distance after Procrustes, % height
  int depth_dir_count = 0;
  int depth_dir_errors = 0;
  double depth_dir_error_rate = 0.0;
  int lr_swap_count = 0;  // frame-limbs judged swapped
  int lr_limb_count = 0;  // frame-limbs examined (4 limbs per scored frame)
  double lr_swap_rate = 0.0;
  // Body orientation (core/orientation.h): frames whose estimated torso yaw falls in the true
  // class, over the scored frames.
  int orientation_correct = 0;
  double orientation_accuracy = 0.0;
  // Per scored frame: |estimated - true torso yaw| (wrapped, degrees). The class accuracy above
  // counts a yaw 5 degrees off as wrong where the truth is near a class boundary, and one 60 off
  // as right inside a wide class; this is the error itself (a front/back flip reads ~180).
  ErrorStats torso_yaw_err_deg;
  // Scored frames with a joint outside the limits table by more than the tolerance.
  int joint_limit_violations = 0;
  double joint_limit_violation_rate = 0.0;
  // Mean over joints and triples of consecutive scored frames (frame t-1, t, t+1, with t in the
  // subset) of |second difference of estimated joints - that of true joints|, both root-aligned
  // (pelvis subtracted per frame), in % of height per frame^2. NaN when no triple exists.
  double accel_err_pct_height = 0.0;
  // Foot skate: for each ankle, over pairs of consecutive scored frames (t-1, t, t in the subset)
  // on both of which the TRUE ankle is within 2 cm of its lowest height (y) over the
  // clip's truth, the horizontal (x, z) distance the estimated ankle moved (camera frame, not
  // root-aligned), in % of height per frame; the mean over such pairs and both ankles. NaN when
  // no pair exists.
  double foot_skate_pct_height = 0.0;
  double time_ms_per_frame = 0.0;  // mean SolvedFrame::time_ms over the solved frames in the subset
  std::array<SegmentMetrics, kNumSegments> segment{};
};

// Per-frame values (one row of frames.csv). NaN where the frame is a miss.
struct FrameMetrics {
  int frame = 0;
  bool keyframe = false;
  std::string status;  // FrameStatusName of the solved frame, "missing" when there is none
  bool scored = false;
  double joint2d_err_px = 0.0;          // mean over the 15 joints
  double joint2d_err_pct_height = 0.0;  // same in % of the image height of the body
  double pck_005 = 0.0;                 // fraction of the 15 joints within 5% (0 for a miss)
  double angle2d_err_deg = 0.0;         // mean over segments with a defined angle
  double mpjae_deg = 0.0;               // mean over the 10 segments
  double pa_mpjpe_pct_height = 0.0;
  int depth_dir_count = 0;
  int depth_dir_errors = 0;
  int lr_swaps = 0;  // swapped limbs out of 4
  bool orientation_correct = false;
  double torso_yaw_err_deg = 0.0;       // |estimated - true torso yaw| (NaN for a miss)
  double joint_limit_excess_deg = 0.0;  // the largest excess over the limits (NaN for a miss)
  double time_ms = 0.0;
};

struct SequenceMetrics {
  SubsetMetrics all;                 // every truth frame
  SubsetMetrics keyframes;           // frames with SolvedFrame::keyframe == true
  std::vector<FrameMetrics> frames;  // one per truth frame, in truth order
  // Silhouettes (filled by AddSilhouetteScores; count 0 when never called).
  ErrorStats silhouette_iou;
  ErrorStats silhouette_precision;
  ErrorStats silhouette_recall;
  ErrorStats silhouette_f_measure;
  // User inputs (filled by SetUserInputs; -1 when unknown).
  InputCounts inputs{-1, -1, -1, -1};
  int baseline_inputs = -1;
  double input_ratio = 0.0;  // inputs.total / baseline_inputs (NaN when unknown)
};

// Scores `solved` against `truth`. Errors: invalid options or body, duplicate frame numbers,
// or a solved frame whose number is not in `truth`.
StatusOr<SequenceMetrics> ComputeSequenceMetrics(const std::vector<FrameTruth>& truth,
                                                 const std::vector<SolvedFrame>& solved,
                                                 const BodyDimensions& true_body,
                                                 const MetricsOptions& options = {});

// Summarises per-frame mask scores (the caller compares masks frame by frame with CompareMasks,
// so that whole mask sequences never have to be held in memory).
void AddSilhouetteScores(const std::vector<MaskScores>& per_frame, SequenceMetrics* metrics);

// Records the inputs of the scored method and of the baseline (Taylor) for the ratio.
void SetUserInputs(const InputCounts& inputs, int baseline_inputs, SequenceMetrics* metrics);

// Stable dotted names, all-frame values at top level and key-frame values under "keyframes.":
//   frames, scored_frames, missed_frames, no_performer_frames, miss_rate,
//   joint2d_err_px.{mean,median,p95}, joint2d_err_pct_height.{mean,median,p95},
//   pck_0.05, pck_0.10, angle2d_err_deg.{...}, mpjae_deg.{...}, pa_mpjpe_pct_height.{...},
//   depth_dir_error_rate, depth_dir_count, lr_swap_rate, orientation_accuracy,
//   torso_yaw_err_deg.{mean,median,p95}, joint_limit_violation_rate, accel_err_pct_height,
//   foot_skate_pct_height, time_ms_per_frame, segment.<segment>.{joint2d_err_pct_height.*,
//   angle2d_err_deg.*, mpjae_deg.*, depth_dir_error_rate},
// then (top level only) silhouette_{iou,precision,recall,f_measure}.{mean,median,p95},
// inputs, inputs_orientation, inputs_directions, inputs_joints, baseline_inputs, input_ratio.
// The order is fixed (not alphabetical) and the same for every sequence.
std::vector<std::pair<std::string, double>> Flatten(const SequenceMetrics& metrics);

// One frames.csv row: frame, keyframe (0/1), scored (0/1), joint2d_err_px,
// joint2d_err_pct_height, pck_0.05, angle2d_err_deg, mpjae_deg, pa_mpjpe_pct_height,
// depth_dir_count, depth_dir_errors, lr_swaps, orientation_correct (0/1), torso_yaw_err_deg,
// joint_limit_excess_deg,
// time_ms. (The status string is FrameMetrics::
// status.)
std::vector<std::pair<std::string, double>> Flatten(const FrameMetrics& frame);

}  // namespace silmocap
