#include "solver/sequence/orientation_inference.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/body_model.h"

namespace silmocap {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
// The least probability the orientation head's cost reads: one frame's confident mistake costs
// at most -log of it.
constexpr double kMinClassProbability = 0.02;
// How much more a torso measured wider than predicted is allowed than one measured narrower.
constexpr double kWiderFactor = 3.0;

struct State {
  int yaw_bin = 0;
  bool arms_a_left = true;
  bool legs_a_left = true;
};

double BinYaw(int bin, int bins) { return -180.0 + (bin + 0.5) * 360.0 / bins; }

bool InClass(double yaw_deg, BodyOrientation o) {
  double lo = 0.0, hi = 0.0;
  OrientationYawRange(o, &lo, &hi);
  double y = WrapDeg180(yaw_deg);
  // The backward classes touch +-180: compare where the range is contiguous.
  if (y < lo - 180.0) y += 360.0;
  if (y > hi + 180.0) y -= 360.0;
  return y >= lo && y <= hi;
}

double FrameCost(const OrientationCues& c,
                 const State& s,
                 int bins,
                 double depth_ratio,
                 const OrientationInferenceOptions& o) {
  if (!c.usable) return 0.0;
  const double yaw = BinYaw(s.yaw_bin, bins) * kDegToRad;
  const double sn = std::sin(yaw), cs = std::cos(yaw);
  double cost = 0.0;
  if (c.width_ratio >= 0.0) {
    // Sec. 3.4: an elliptic torso of depth k * width is seen cos^2 + k^2 sin^2 wide (squared).
    // One-sided: an arm over the torso's edge only ever widens the measured torso, so a torso
    // measured wider than the yaw predicts costs much less than one measured narrower.
    const double r = TorsoWidthRatioAtYaw(cs, sn, depth_ratio);
    const double d = r - std::min(1.0, c.width_ratio);
    const double e = d / (d > 0.0 ? o.width_sigma : o.width_sigma * kWiderFactor);
    cost += e * e;
  }
  // Forward is (sin yaw, 0, cos yaw) in the camera frame: travel and knees along +x say sin > 0.
  cost -= o.travel_weight * std::clamp(c.travel / o.travel_speed, -1.0, 1.0) * sn;
  cost -= o.knee_weight * std::clamp(c.knee_forward, -2.0, 2.0) * sn;
  // Feet moving down the image: coming nearer, so facing the camera (forward has z = cos yaw > 0).
  // Linear in cos yaw, like travel in sin yaw. (Tried: only the hemisphere, a step in cos yaw:
  // the same on 7 of 8 azimuths of the rendered perspective walk, and worse at 225, where 0.74 of
  // the frames were in class against 0.96; docs/decisions.md.)
  const double rate = std::abs(c.approach);
  if (rate > o.approach_min_rate) {
    const double strength =
        std::min(1.0, (rate - o.approach_min_rate) / (o.approach_rate - o.approach_min_rate));
    cost -= o.approach_weight * strength * (c.approach > 0.0 ? cs : -cs);
  }
  // The performer's left root lies cos(yaw) * offset along image x from the torso axis.
  cost -= o.attachment_weight * c.arms_attachment * (s.arms_a_left ? cs : -cs);
  cost -= o.attachment_weight * c.legs_attachment * (s.legs_a_left ? cs : -cs);
  // The left side is nearer the camera when its axis (cos yaw, 0, -sin yaw) has z > 0.
  const double left_nearness = -sn;
  const double legs_a = s.legs_a_left ? left_nearness : -left_nearness;
  const double arms_a = s.arms_a_left ? left_nearness : -left_nearness;
  cost -= o.occlusion_weight * c.legs_a_nearer * legs_a;
  cost -= o.occlusion_weight * (c.arm_a_front_of_torso * arms_a - c.arm_b_front_of_torso * arms_a);
  cost -= o.occlusion_weight * c.arms_a_nearer * arms_a;
  // The part network: its sides along the tracked limbs, and its own roots' order (issue 21).
  cost -= o.part_side_weight * c.arms_a_left_parts * (s.arms_a_left ? 1.0 : -1.0);
  cost -= o.part_side_weight * c.legs_a_left_parts * (s.legs_a_left ? 1.0 : -1.0);
  cost -= o.part_facing_weight * c.parts_facing * cs;
  if (c.parts_orientation && o.part_orientation_weight > 0.0) {
    const int k = static_cast<int>(OrientationFromYaw(BinYaw(s.yaw_bin, bins)));
    cost -= o.part_orientation_weight *
            std::log(std::max((*c.parts_orientation)[k], kMinClassProbability));
  }
  return cost;
}

}  // namespace

std::vector<OrientationEstimate> InferOrientation(
    const std::vector<OrientationCues>& cues,
    const std::vector<OrientationConstraint>& constraints,
    double torso_depth_ratio,
    const OrientationInferenceOptions& options) {
  const int n = static_cast<int>(cues.size());
  const int bins = options.yaw_bins;
  const int num_states = bins * 4;
  auto state_of = [&](int k) { return State{k / 4, (k % 4 & 1) == 0, (k % 4 & 2) == 0}; };
  std::vector<OrientationEstimate> out(n);
  if (n == 0) return out;
  // Transition cost between states (the same for every frame pair).
  std::vector<double> transition(static_cast<size_t>(num_states) * num_states);
  for (int a = 0; a < num_states; ++a) {
    const State sa = state_of(a);
    for (int b = 0; b < num_states; ++b) {
      const State sb = state_of(b);
      const double turn = std::abs(WrapDeg180(BinYaw(sa.yaw_bin, bins) - BinYaw(sb.yaw_bin, bins)));
      double c = options.turn_cost_per_deg * turn;
      if (sa.arms_a_left != sb.arms_a_left) c += options.side_switch_cost;
      if (sa.legs_a_left != sb.legs_a_left) c += options.side_switch_cost;
      transition[static_cast<size_t>(a) * num_states + b] = c;
    }
  }
  std::vector<double> cost(num_states), next(num_states);
  std::vector<int> back(static_cast<size_t>(n) * num_states, 0);
  auto frame_cost = [&](int t, int k) {
    const State s = state_of(k);
    if (t < static_cast<int>(constraints.size()) && constraints[t].orientation &&
        !InClass(BinYaw(s.yaw_bin, bins), *constraints[t].orientation)) {
      return kInf;
    }
    double held = 0.0;
    if (t < static_cast<int>(constraints.size()) && constraints[t].held &&
        !InClass(BinYaw(s.yaw_bin, bins), *constraints[t].held)) {
      held = options.stated_hold_cost;
    }
    return held + FrameCost(cues[t], s, bins, torso_depth_ratio, options);
  };
  for (int k = 0; k < num_states; ++k) cost[k] = frame_cost(0, k);
  for (int t = 1; t < n; ++t) {
    for (int b = 0; b < num_states; ++b) {
      double best = kInf;
      int arg = 0;
      for (int a = 0; a < num_states; ++a) {
        const double c = cost[a] + transition[static_cast<size_t>(a) * num_states + b];
        if (c < best) {
          best = c;
          arg = a;
        }
      }
      next[b] = best + frame_cost(t, b);
      back[static_cast<size_t>(t) * num_states + b] = arg;
    }
    std::swap(cost, next);
  }
  int k = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  for (int t = n - 1; t >= 0; --t) {
    const State s = state_of(k);
    OrientationEstimate& e = out[t];
    e.yaw_deg = WrapDeg180(BinYaw(s.yaw_bin, bins));
    e.orientation = OrientationFromYaw(e.yaw_deg);
    e.arms_a_is_left = s.arms_a_left;
    e.legs_a_is_left = s.legs_a_left;
    if (t > 0) k = back[static_cast<size_t>(t) * num_states + k];
  }
  return out;
}

}  // namespace silmocap
