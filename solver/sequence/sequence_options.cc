// The option tables of the sequence solver (core/option_table.h): solver.sequence.* and its
// track.*, orientation.* and signs.* parts.
#include "core/option_table.h"
#include "solver/sequence/sequence_solver.h"

namespace silmocap {

const OptionTable<Track2dOptions>& Track2dOptionsTable() {
  static const auto* table = [] {
    using O = Track2dOptions;
    auto* t = new OptionTable<O>("solver.sequence.track");
    t->Double("window_deg",
              &O::window_deg,
              InRange(2, 90),
              "half-width of each tracked angle search around its prediction (deg)");
    t->Double("ratio_window",
              &O::ratio_window,
              InRange(0.02, 1),
              "half-width of each tracked foreshortening search around its prediction");
    t->Integer("angle_divisions",
               &O::angle_divisions,
               InRange(2, 64),
               "Algorithm 1's numberOfDivision inside a tracked window");
    t->Double("fallback_drop",
              &O::fallback_drop,
              InRange(0, 1),
              "the fresh per-frame fit replaces the tracked one when its S is higher by this");
    t->Double("seen_exposed_fraction",
              &O::seen_exposed_fraction,
              InRange(0, 1),
              "a segment with less of its area clear of the others is unseen (interpolated)");
    t->Double("scale_percentile",
              &O::scale_percentile,
              InRange(0.5, 1),
              "the standing height is this percentile of the silhouette heights nearby");
    t->Integer("scale_window_frames",
               &O::scale_window_frames,
               InRange(1, 100000),
               "frames either side for the standing height");
    t->Double("cue_pairing_switch_cost",
              &O::cue_pairing_switch_cost,
              InRange(0, 1000),
              "cost of a joint-cue source's limbs changing pairing between frames (joint misses)");
    t->Nest(&O::chain, ChainViterbiOptionsTable());
    return t;
  }();
  return *table;
}

Status Track2dOptions::Validate() const { return Track2dOptionsTable().Validate(*this); }

const OptionTable<OrientationInferenceOptions>& OrientationInferenceOptionsTable() {
  static const auto* table = [] {
    using O = OrientationInferenceOptions;
    auto* t = new OptionTable<O>("solver.sequence.orientation");
    t->Integer("yaw_bins", &O::yaw_bins, InRange(8, 360), "yaw states over the circle");
    t->Double("width_sigma",
              &O::width_sigma,
              InRangeOpenMin(0, 1),
              "standard deviation of the measured torso width ratio");
    t->Double(
        "travel_weight", &O::travel_weight, InRange(0, 100), "weight of the direction of travel");
    t->Double("travel_speed",
              &O::travel_speed,
              InRangeOpenMin(0, 10),
              "pelvis speed of full travel weight (standing heights / s)");
    t->Double("approach_weight",
              &O::approach_weight,
              InRange(0, 100),
              "weight of the feet moving down or up the image (perspective approach)");
    t->Double("approach_min_rate",
              &O::approach_min_rate,
              InRange(0, 10),
              "foot-line speed below which it says nothing (standing heights / s)");
    t->Double("approach_rate",
              &O::approach_rate,
              InRangeOpenMin(0, 10),
              "foot-line speed of full approach weight (standing heights / s)");
    t->Double("approach_window_s",
              &O::approach_window_s,
              InRangeOpenMin(0, 10),
              "how far on either side of a frame the foot-line speed looks (s)");
    t->Constraint([](const O& o) {
      return o.approach_rate > o.approach_min_rate
                 ? Status::Ok()
                 : InvalidArgument(
                       "solver.sequence.orientation.approach_rate = {}: must be > "
                       "solver.sequence.orientation.approach_min_rate = {}",
                       o.approach_rate,
                       o.approach_min_rate);
    });
    t->Double("knee_weight", &O::knee_weight, InRange(0, 100), "weight of where bent knees point");
    t->Double("attachment_weight",
              &O::attachment_weight,
              InRange(0, 100),
              "weight of where the tracked limbs hang from");
    t->Double("occlusion_weight",
              &O::occlusion_weight,
              InRange(0, 100),
              "weight of the occlusion order the image shows");
    t->Double("part_side_weight",
              &O::part_side_weight,
              InRange(0, 100),
              "weight of the part network's sides along the tracked limbs");
    t->Double("part_facing_weight",
              &O::part_facing_weight,
              InRange(0, 100),
              "weight of the part network's own left and right roots (facing)");
    t->Double("part_orientation_weight",
              &O::part_orientation_weight,
              InRange(0, 100),
              "weight of the part network's orientation head");
    t->Double("turn_cost_per_deg",
              &O::turn_cost_per_deg,
              InRange(0, 100),
              "cost per degree of yaw change between frames");
    t->Double("side_switch_cost",
              &O::side_switch_cost,
              InRange(0, 1e6),
              "cost of exchanging a limb pair's sides between frames");
    t->Double("stated_hold_cost",
              &O::stated_hold_cost,
              InRange(0, 1e6),
              "cost per frame of leaving the orientation the user last stated");
    return t;
  }();
  return *table;
}

Status OrientationInferenceOptions::Validate() const {
  return OrientationInferenceOptionsTable().Validate(*this);
}

const OptionTable<DepthSignOptions>& DepthSignOptionsTable() {
  static const auto* table = [] {
    using O = DepthSignOptions;
    auto* t = new OptionTable<O>("solver.sequence.signs");
    t->Double("limit_margin_deg",
              &O::limit_margin_deg,
              InRangeOpenMin(0, 90),
              "soft margin of the joint limits (deg)");
    t->Double("limit_weight", &O::limit_weight, InRange(0, 1000), "weight of the joint limits");
    t->Double("transition_weight",
              &O::transition_weight,
              InRange(0, 100),
              "cost per degree a segment turns between frames");
    t->Double("occlusion_weight",
              &O::occlusion_weight,
              InRange(0, 100),
              "weight of the occlusion order the image shows");
    t->Double("prior_weight",
              &O::prior_weight,
              InRange(0, 100),
              "weight of the learnt pose prior (per nat)");
    return t;
  }();
  return *table;
}

Status DepthSignOptions::Validate() const { return DepthSignOptionsTable().Validate(*this); }

const OptionTable<SequenceOptions>& SequenceOptionsTable() {
  static const auto* table = [] {
    using O = SequenceOptions;
    auto* t = new OptionTable<O>("solver.sequence");
    t->Bool("enabled",
            &O::enabled,
            "solve runs the sequence solver (false: the paper's per-frame pipeline)");
    t->Text("pose_prior",
            &O::pose_prior,
            "the arms' 2D pose prior: builtin | none | a file from `silmocap prior`",
            "must be builtin, none or a file");
    t->Nest(&O::part_evidence, PartEvidenceOptionsTable());
    t->Nest(&O::track, Track2dOptionsTable());
    t->Nest(&O::orientation, OrientationInferenceOptionsTable());
    t->Nest(&O::signs, DepthSignOptionsTable());
    return t;
  }();
  return *table;
}

Status SequenceOptions::Validate() const { return SequenceOptionsTable().Validate(*this); }

Status SequenceSolverOptions::Validate() const {
  SILMOCAP_RETURN_IF_ERROR(fit2d.Validate());
  SILMOCAP_RETURN_IF_ERROR(lift3d.Validate());
  SILMOCAP_RETURN_IF_ERROR(sequence.Validate());
  return refine.Validate();
}

}  // namespace silmocap
