#include "eval/sequence_user.h"

#include <cmath>
#include <map>

#include <glm/geometric.hpp>

#include "core/orientation.h"

namespace silmocap {

StatusOr<UserInputs> SimulateSequenceUser(const std::vector<FrameTruth>& truth,
                                          const std::vector<int>& keyframes,
                                          const std::vector<SolvedFrame>& automatic,
                                          const BodyDimensions& true_body,
                                          const SimulatedUserOptions& options,
                                          InputCounts* counts) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  SILMOCAP_RETURN_IF_ERROR(true_body.Validate());
  std::map<int, const FrameTruth*> truth_at;
  for (const FrameTruth& t : truth) truth_at[t.frame] = &t;
  std::map<int, const SolvedFrame*> solved_at;
  for (const SolvedFrame& f : automatic) solved_at[f.frame] = &f;
  InputCounts c;
  UserInputs inputs;
  for (int key : keyframes) {
    auto t_it = truth_at.find(key);
    if (t_it == truth_at.end()) {
      return InvalidArgument("sequence user: key frame {}: no ground truth for this frame", key);
    }
    const FrameTruth& t = *t_it->second;
    auto s_it = solved_at.find(key);
    const SolvedFrame* s = s_it == solved_at.end() ? nullptr : s_it->second;
    const bool lifted =
        s != nullptr && (s->status == FrameStatus::kOk || s->status == FrameStatus::kInterpolated);
    KeyframeInput entry;
    entry.frame = key;
    // Rule 1.
    if (!lifted || OrientationFromYaw(s->params.torso_yaw_deg()) != t.orientation) {
      entry.orientation = t.orientation;
      ++c.orientation;
    }
    // Rule 2.
    for (int i = 0; i < kNumSegments; ++i) {
      const Segment seg = SegmentAt(i);
      if (seg == Segment::kHead) continue;
      if (!(t.segments[i].foreshortening < options.foreshortening_threshold)) continue;
      const bool distal_nearer = t.segments[i].nearer_end == NearerEnd::kDistal;
      bool wrong = true;
      if (lifted) {
        const double dz =
            s->joints3d[Index(DistalJoint(seg))].z - s->joints3d[Index(ProximalJoint(seg))].z;
        wrong = (dz > 0.0) != distal_nearer;
      }
      if (!wrong) continue;
      entry.direction[i] = distal_nearer ? DepthDirection::kToward : DepthDirection::kAway;
      ++c.directions;
    }
    // Rule 3.
    for (int j = 0; j < kNumJoints; ++j) {
      const Joint joint = JointAt(j);
      if (joint == Joint::kPelvis) continue;
      const double tolerance_px = options.occlusion_tolerance *
                                  true_body.length(CorrectionReferenceSegment(joint)) * t.scale;
      const double off_px = lifted ? glm::length(s->joints2d[j] - t.joints2d[j])
                                   : std::numeric_limits<double>::infinity();
      if (off_px <= tolerance_px) continue;  // false for NaN: a NaN joint is corrected
      entry.joints_px[joint] = t.joints2d[j];
      ++c.joints;
    }
    if (entry.CountInputs() > 0) inputs.Add(entry);
  }
  c.total = c.orientation + c.directions + c.joints;
  if (counts != nullptr) *counts = c;
  return inputs;
}

}  // namespace silmocap
