#include "solver/sequence/sequence_solver.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

#include "core/pose.h"
#include "solver/sequence/part_sides.h"
#include "solver/sequence/pose_prior.h"
#include "solver/sequence/torso_width.h"

namespace silmocap {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// The farthest frames within `reach` of t on either side where the performer was seen (t itself
// where none): the ends of the finite differences of the orientation cues, which skip frames
// without a performer. `Frames` is any vector of records with a `status` (TrackedFrame,
// SequenceObservation).
template <typename Frames>
std::pair<int, int> SeenReach(const Frames& frames, int t, int reach) {
  const int n = static_cast<int>(frames.size());
  int lo = t, hi = t;
  for (int k = 1; k <= reach; ++k) {
    if (t - k >= 0 && frames[t - k].status == FrameStatus::kOk) lo = t - k;
    if (t + k < n && frames[t + k].status == FrameStatus::kOk) hi = t + k;
  }
  return {lo, hi};
}

// OrientationCues::approach of every frame: how fast the silhouette's foot line moves down the
// image (standing heights per second), between the farthest performer frames within half of
// `window_s` on either side. Through a perspective camera above the feet, a performer coming
// nearer grows about the horizon, so the feet move down the image at (camera height / body
// height) times the growth rate; a performer moving in place (a crouch, raised arms, a dance)
// keeps the feet on the same line even where the silhouette's height changes by a third. The
// foot line and the height are the `percentile` of the box's bottom and height within the other
// half of `window_s` on either side of a frame: the foot on the ground, over a stride.
std::vector<double> ApproachRates(const std::vector<SequenceObservation>& observations,
                                  double fps,
                                  double window_s,
                                  double percentile) {
  const int n = static_cast<int>(observations.size());
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * window_s * fps)));
  std::vector<double> heights(n), bottoms(n);
  for (int t = 0; t < n; ++t) {
    const NormalizedSilhouette& s = observations[t].silhouette;
    heights[t] = s.box_height_px;
    bottoms[t] = s.box_origin_px.y + s.box_height_px;
  }
  const std::vector<double> height = WindowedPercentile(observations, heights, half, percentile);
  const std::vector<double> foot = WindowedPercentile(observations, bottoms, half, percentile);
  std::vector<double> rate(n, 0.0);
  for (int t = 0; t < n; ++t) {
    if (observations[t].status != FrameStatus::kOk || !(height[t] > 0.0)) continue;
    const auto [lo, hi] = SeenReach(observations, t, half);
    if (hi > lo) rate[t] = (foot[hi] - foot[lo]) / (hi - lo) * fps / height[t];
  }
  return rate;
}

// The cues of one tracked frame (solver/sequence/orientation_inference.h).
OrientationCues CuesOf(const std::vector<TrackedFrame>& frames,
                       const SequenceObservation& observation,
                       const OcclusionEvidence& occlusion,
                       int t,
                       double fps,
                       double approach,
                       const BodyDimensions& body) {
  OrientationCues c;
  const TrackedFrame& f = frames[t];
  if (f.status != FrameStatus::kOk) return c;
  c.usable = true;
  const Pose2d& p = f.pose;
  c.width_ratio = MeasureTorsoWidthRatio(
      observation.silhouette, p, body.diameter(Segment::kTorso), body.Height());
  c.legs_a_nearer = occlusion.legs_left_front;
  c.arms_a_nearer = occlusion.arms_left_front;
  c.arm_a_front_of_torso = std::max(occlusion.front_of_torso[Index(Segment::kLeftUpperArm)],
                                    occlusion.front_of_torso[Index(Segment::kLeftLowerArm)]);
  c.arm_b_front_of_torso = std::max(occlusion.front_of_torso[Index(Segment::kRightUpperArm)],
                                    occlusion.front_of_torso[Index(Segment::kRightLowerArm)]);
  const double height = p.height_px;
  // Travel: the pelvis's image-x velocity over up to 3 frames either side.
  const auto [a, b] = SeenReach(frames, t, 3);
  if (b > a && height > 0.0) {
    const double dx = frames[b].pose.joints_px[Index(Joint::kPelvis)].x -
                      frames[a].pose.joints_px[Index(Joint::kPelvis)].x;
    c.travel = dx / (b - a) * fps / height;
  }
  c.approach = approach;
  // Knees point forward: each knee's offset along image x from its hip-ankle chord, in units of
  // a tenth of the height.
  for (Segment upper : {Segment::kLeftUpperLeg, Segment::kRightUpperLeg}) {
    const glm::dvec2 hip = p.joints_px[Index(ProximalJoint(upper))];
    const glm::dvec2 knee = p.joints_px[Index(DistalJoint(upper))];
    const glm::dvec2 ankle = p.joints_px[Index(DistalJoint(
        upper == Segment::kLeftUpperLeg ? Segment::kLeftLowerLeg : Segment::kRightLowerLeg))];
    const double dy = ankle.y - hip.y;
    if (std::abs(dy) < 1e-6 || height <= 0.0) continue;
    const double chord_x = hip.x + (ankle.x - hip.x) * (knee.y - hip.y) / dy;
    c.knee_forward += std::clamp((knee.x - chord_x) / (0.1 * height), -1.0, 1.0);
  }
  const double s = height / body.Height();
  // Where the tracked limbs hang from. The fit places the roots from its own torso width, which
  // the limbs inflate; so only the side is read from the pose, and the strength is the |cos yaw|
  // the measured width implies (0 in profile, where the roots' order says nothing).
  const double implied_cos =
      c.width_ratio < 0.0 ? 0.0 : TorsoCosYaw(c.width_ratio, body.torso_depth_ratio);
  auto attachment = [&](Joint left, double offset_m) {
    if (offset_m <= 0.0 || s <= 0.0) return 0.0;
    const double dx = p.joints_px[Index(left)].x - p.joints_px[Index(MirrorJoint(left))].x;
    return dx > 0.0 ? implied_cos : (dx < 0.0 ? -implied_cos : 0.0);
  };
  c.arms_attachment = attachment(Joint::kLeftShoulder, body.shoulder_offset_m);
  c.legs_attachment = attachment(Joint::kLeftHip, body.hip_offset_m);
  if (observation.parts != nullptr) {
    const PartSideEvidence sides = MeasurePartSides(*observation.parts, p, body);
    c.arms_a_left_parts = sides.arms_a_left;
    c.legs_a_left_parts = sides.legs_a_left;
    c.parts_facing = sides.facing;
    c.parts_orientation = observation.parts->orientation;
  }
  return c;
}

// Image angle and foreshortening of the segments whose joints the user moved, at the lift's
// scale s = height / the body's height (Sec. 3.4.1): `body` is the one the frames are lifted with.
void RemeasureFromJoints(const std::map<Joint, glm::dvec2>& joints,
                         const BodyDimensions& body,
                         Pose2d* p) {
  if (joints.empty()) return;
  for (const auto& [joint, px] : joints) p->joints_px[Index(joint)] = px;
  const double s = p->height_px / body.Height();
  for (int i = 0; i < kNumSegments; ++i) {
    const Segment seg = SegmentAt(i);
    if (joints.count(ProximalJoint(seg)) == 0 && joints.count(DistalJoint(seg)) == 0) continue;
    MeasureSegmentFromJoints(seg, body.length(seg) * s, p);
  }
}

// SequenceObservation::interior_edges: at each normalised pixel whose 4 neighbours are all in
// the silhouette, the largest Sobel gradient magnitude over R, G and B at the image pixel it maps
// to (levels per pixel, /8 so that a step of L levels reads about L), 0 elsewhere.
ImageGray8 InteriorEdges(const ImageRgb8& image, const NormalizedSilhouette& sil) {
  const BitMask& m = sil.mask;
  ImageGray8 out(m.width, m.height);
  for (int v = 1; v + 1 < m.height; ++v) {
    for (int u = 1; u + 1 < m.width; ++u) {
      if (!m.Get(u, v) || !m.Get(u - 1, v) || !m.Get(u + 1, v) || !m.Get(u, v - 1) ||
          !m.Get(u, v + 1)) {
        continue;
      }
      const glm::dvec2 p = sil.ToImage(glm::dvec2(u + 0.5, v + 0.5));
      const int x = std::clamp(static_cast<int>(p.x), 1, image.width - 2);
      const int y = std::clamp(static_cast<int>(p.y), 1, image.height - 2);
      double best = 0.0;
      for (int c = 0; c < 3; ++c) {
        auto at = [&](int dx, int dy) { return static_cast<double>(image.at(x + dx, y + dy)[c]); };
        const double gx =
            (at(1, -1) + 2 * at(1, 0) + at(1, 1)) - (at(-1, -1) + 2 * at(-1, 0) + at(-1, 1));
        const double gy =
            (at(-1, 1) + 2 * at(0, 1) + at(1, 1)) - (at(-1, -1) + 2 * at(0, -1) + at(1, -1));
        best = std::max(best, std::sqrt(gx * gx + gy * gy) / 8.0);
      }
      out.at(u, v) = static_cast<uint8_t>(std::min(255.0, best));
    }
  }
  return out;
}

// The user's joint corrections reach the frames between key frames (as the paper's
// interpolation carries a corrected key pose to its neighbours): on every key frame the user
// looked at, each joint's correction (user - tracked, relative to the pelvis, performer-sided)
// is known, 0 where the user left the joint as it was; between two key frames the corrections
// are interpolated linearly and added to the tracked joints, whose segments are then measured
// again. Frames before the first and after the last key frame keep the tracked pose.
void PropagateCorrections(const std::vector<bool>& is_key,
                          const std::vector<const KeyframeInput*>& stated,
                          const std::vector<std::array<glm::dvec2, kNumJoints>>& tracked,
                          const BodyDimensions& body,
                          std::vector<Pose2d>* poses,
                          std::vector<SignFrame>* sign_frames) {
  const int n = static_cast<int>(poses->size());
  const int pelvis = Index(Joint::kPelvis);
  std::vector<int> corrected;  // the key frames (anchors), and whether any has a correction
  bool any = false;
  for (int t = 0; t < n; ++t) {
    if (is_key[t] && (*sign_frames)[t].usable) corrected.push_back(t);
    if (is_key[t] && stated[t] != nullptr && !stated[t]->joints_px.empty()) any = true;
  }
  if (!any) return;
  auto delta = [&](int t) {
    std::array<glm::dvec2, kNumJoints> d{};
    const Pose2d& p = (*poses)[t];
    for (int j = 0; j < kNumJoints; ++j) {
      d[j] = (p.joints_px[j] - p.joints_px[pelvis]) - (tracked[t][j] - tracked[t][pelvis]);
    }
    return d;
  };
  for (size_t k = 0; k + 1 < corrected.size(); ++k) {
    const int a = corrected[k], b = corrected[k + 1];
    const std::array<glm::dvec2, kNumJoints> da = delta(a), db = delta(b);
    for (int t = a + 1; t < b; ++t) {
      SignFrame& sf = (*sign_frames)[t];
      if (!sf.usable || (stated[t] != nullptr && !stated[t]->joints_px.empty())) continue;
      const double w = static_cast<double>(t - a) / (b - a);
      std::map<Joint, glm::dvec2> moved;
      Pose2d& p = (*poses)[t];
      for (int j = 0; j < kNumJoints; ++j) {
        if (j == pelvis) continue;
        const glm::dvec2 d = (1.0 - w) * da[j] + w * db[j];
        if (glm::length(d) > 1e-9) moved[static_cast<Joint>(j)] = p.joints_px[j] + d;
      }
      RemeasureFromJoints(moved, body, &p);
      for (int i = 0; i < kNumSegments; ++i) {
        sf.angle_deg[i] = p.segments[i].angle_deg;
        sf.tilt_deg[i] = std::acos(std::clamp(p.segments[i].foreshortening, 0.0, 1.0)) * kRadToDeg;
      }
    }
  }
}

// The user's statements per frame of an n-frame clip: the orientation as a constraint (hard on
// its frame, held softly on the frames after it until restated, as UserInputs::At reads a
// statement), and the entry itself (null where the user said nothing). An entry outside the
// clip is an error.
Status StatementsPerFrame(const UserInputs& inputs,
                          int n,
                          std::vector<OrientationConstraint>* constraints,
                          std::vector<const KeyframeInput*>* stated) {
  constraints->assign(n, OrientationConstraint{});
  stated->assign(n, nullptr);
  for (const KeyframeInput& e : inputs.entries()) {
    if (e.frame < 0 || e.frame >= n) {
      return OutOfRange(
          "user inputs: an entry for frame {} is outside the clip (frames 0..{})", e.frame, n - 1);
    }
    (*constraints)[e.frame].orientation = e.orientation;
    (*stated)[e.frame] = &e;
  }
  for (int t = 0; t < n; ++t) {
    if (!(*constraints)[t].orientation) (*constraints)[t].held = inputs.OrientationAt(t);
  }
  return Status::Ok();
}

// A tracked frame's pose with the limbs relabelled to the performer's sides the orientation pass
// chose (tracked identities -> performer's left and right).
Pose2d PerformerSided(const Pose2d& tracked, const OrientationEstimate& orientation) {
  Pose2d p = tracked;
  if (!orientation.arms_a_is_left) SwapSides(kArms, &p);
  if (!orientation.legs_a_is_left) SwapSides(kLegs, &p);
  p.image_sided = false;
  return p;
}

// What the sign inference reads of a performer-sided frame: its angles and |tilts| (Eq. 5), the
// yaw, the user's directions, and the occlusion evidence moved to the performer's sides as the
// pose was.
SignFrame SignFrameOf(const Pose2d& p,
                      OcclusionEvidence ev,
                      const OrientationEstimate& orientation,
                      const KeyframeInput* stated) {
  SignFrame s;
  s.usable = true;
  s.yaw_deg = orientation.yaw_deg;
  for (int i = 0; i < kNumSegments; ++i) {
    s.angle_deg[i] = p.segments[i].angle_deg;
    s.tilt_deg[i] = std::acos(std::clamp(p.segments[i].foreshortening, 0.0, 1.0)) * kRadToDeg;
    if (stated != nullptr) s.user[i] = stated->direction[i];
  }
  if (!orientation.arms_a_is_left) {
    SwapSides(kArms, &ev.front_of_torso);
    ev.arms_left_front = -ev.arms_left_front;
  }
  if (!orientation.legs_a_is_left) {
    SwapSides(kLegs, &ev.front_of_torso);
    ev.legs_left_front = -ev.legs_left_front;
  }
  s.front_of_torso = ev.front_of_torso;
  for (Segment seg : {Segment::kLeftUpperArm, Segment::kLeftLowerArm}) {
    s.left_nearer_than_right[Index(seg)] = ev.arms_left_front;
  }
  for (Segment seg : {Segment::kLeftUpperLeg, Segment::kLeftLowerLeg}) {
    s.left_nearer_than_right[Index(seg)] = ev.legs_left_front;
  }
  return s;
}

// Taylor's lift (Sec. 3.4.1) of one performer-sided frame with its depth signs: every segment's
// direction from its image angle and signed tilt, the pelvis from the image (Eq. 4) at
// s = height / the body's height, the torso's yaw as the orientation pass inferred it.
SolvedFrame LiftFrame(const TrackedFrame& tracked,
                      const Pose2d& p,
                      const SignFrame& sign_frame,
                      const SegmentSigns& signs,
                      const OrientationEstimate& orientation,
                      const BodyDimensions& body) {
  SolvedFrame f;
  f.frame = tracked.frame;
  f.status = tracked.status;
  if (f.status != FrameStatus::kOk) return f;
  const double s = p.height_px / body.Height();
  SkeletonPose skel;
  const glm::dvec2 pelvis = p.joints_px[Index(Joint::kPelvis)];
  skel.pelvis = glm::dvec3(pelvis.x / s, -pelvis.y / s, 0.0);  // Eq. (4), image y down
  for (int i = 0; i < kNumSegments; ++i) {
    skel.direction[i] =
        DirectionFromAngles(sign_frame.angle_deg[i], signs[i] * sign_frame.tilt_deg[i]);
  }
  const glm::dvec3 torso = skel.direction[Index(Segment::kTorso)];
  skel.torso_left = TorsoLeftFromYaw(torso, orientation.yaw_deg);
  f.params = ToParams(skel);
  // The head keeps its own image angle with the torso's tilt (1-DOF head); the yaw as inferred.
  f.params.torso_yaw_deg() = orientation.yaw_deg;
  f.joints3d = ForwardKinematics(f.params, body);
  f.joints2d = p.joints_px;
  f.segments = p.segments;
  f.fit_score = tracked.score;
  f.scale = s;
  return f;
}

// Frame t's joint cues of every source on the performer's sides (cue_pairing.h: the solver's
// sides decide; a source's label that disagrees is used swapped), those the chain search would
// ignore left out.
std::vector<RefineCue> PerformerSidedRefineCues(const std::vector<PairedCues>& cues,
                                                int t,
                                                const OrientationEstimate& orientation,
                                                const SequenceOptions& options) {
  std::vector<RefineCue> out;
  const double min_confidence = options.track.chain.cue_min_confidence;
  for (const PairedCues& source : cues) {
    if (t >= static_cast<int>(source.frames.size())) continue;
    const JointCueFrame f = PerformerSidedCues(
        source.frames[t], orientation.arms_a_is_left, orientation.legs_a_is_left);
    for (int j = 0; j < kNumJoints; ++j) {
      const JointCue& c = f.joints[j];
      if (c.confidence <= 0.0 || c.confidence < min_confidence) continue;
      out.push_back({static_cast<Joint>(j), c.image_px, c.confidence});
    }
  }
  return out;
}

// Per source, how often its sides disagreed with the orientation pass's.
std::vector<CueSideReport> CueSides(const SequenceTrack& track,
                                    const std::vector<OrientationEstimate>& orientation) {
  std::vector<bool> arms(orientation.size()), legs(orientation.size());
  for (size_t t = 0; t < orientation.size(); ++t) {
    arms[t] = orientation[t].arms_a_is_left;
    legs[t] = orientation[t].legs_a_is_left;
  }
  std::vector<CueSideReport> out;
  for (const PairedCues& c : track.joint_cues) out.push_back(CountSideDisagreements(c, arms, legs));
  return out;
}

// The continuous refinement (solver/refine/refine.h) of the lifted frames `out`, in place: each
// refined frame's parameters, 3D joints, 2D joints (the refined pose projected, Eq. 4), segments
// and scale. The user's joints are clicks, the user's directions fixed sides.
StatusOr<RefineSummary> RefineSolved(const SequenceTrack& track,
                                     const std::vector<const KeyframeInput*>& stated,
                                     const std::vector<OrientationEstimate>& orientation,
                                     const std::vector<SegmentSigns>& signs,
                                     const SequenceSolverOptions& options,
                                     std::vector<SolvedFrame>* out) {
  const int n = static_cast<int>(out->size());
  const BodyDimensions& body = options.lift3d.body;
  std::vector<RefineFrame> frames(n);
  for (int t = 0; t < n; ++t) {
    const SolvedFrame& f = (*out)[t];
    RefineFrame& r = frames[t];
    r.usable = f.status == FrameStatus::kOk && f.scale > 0.0;
    if (!r.usable) continue;
    r.initial = f.params;
    r.scale = f.scale;
    r.tracked_px = f.joints2d;
    r.has_tracked = true;
    if (t < static_cast<int>(track.silhouettes.size()) && track.silhouettes[t].mask.width > 0) {
      r.silhouette = &track.silhouettes[t];
    }
    for (int i = 0; i < kNumSegments; ++i) r.signs[i] = signs[t][i] >= 0 ? 1 : -1;
    r.cues = PerformerSidedRefineCues(track.joint_cues, t, orientation[t], options.sequence);
    if (stated[t] != nullptr) {
      r.clicked_px = stated[t]->joints_px;
      for (int i = 0; i < kNumSegments; ++i) {
        if (!stated[t]->direction[i].has_value()) continue;
        r.user_direction[i] = true;
        r.signs[i] = *stated[t]->direction[i] == DepthDirection::kToward ? 1 : -1;
      }
    }
  }
  SILMOCAP_ASSIGN_OR_RETURN(RefineResult result, RefineSequence(frames, body, options.refine));
  for (int t = 0; t < n; ++t) {
    if (!result.refined[t]) continue;
    SolvedFrame& f = (*out)[t];
    // Angles back to their canonical ranges (the refinement unwraps them over time); the yaw and
    // the head's own angle survive the round trip.
    f.params = ToParams(ToSkeleton(result.params[t]));
    f.joints3d = ForwardKinematics(f.params, body);
    f.scale = result.scale[t];
    for (int j = 0; j < kNumJoints; ++j) f.joints2d[j] = ProjectToImage(f.joints3d[j], f.scale);
    for (int i = 0; i < kNumSegments; ++i) {
      const Segment seg = SegmentAt(i);
      f.segments[i].angle_deg = f.params.angle_deg(seg);
      f.segments[i].foreshortening = std::cos(f.params.tilt_deg(seg) / kRadToDeg);
    }
    f.refined = true;
  }
  return result.summary;
}

// The part network's joint peaks as cues (confidence: the peak's height, clamped to [0, 1]).
JointCues PartPeakCues(const std::vector<SequenceObservation>& observations,
                       const std::string& model) {
  JointCues cues;
  cues.source = JointCueSource::kPartNetwork;
  cues.origin = model;
  cues.frames.resize(observations.size());
  for (size_t t = 0; t < observations.size(); ++t) {
    if (observations[t].parts == nullptr) continue;
    for (int j = 0; j < kNumJoints; ++j) {
      const JointPeak& p = observations[t].parts->peaks[j];
      cues.frames[t].joints[j] = {p.image_xy, std::clamp(p.confidence, 0.0, 1.0)};
    }
  }
  return cues;
}

}  // namespace

SequenceRecorder::SequenceRecorder(const SequenceSolverOptions& options)
    : normalized_height_px_(options.fit2d.normalized_height_px),
      part_model_path_(options.sequence.part_evidence.model) {}
SequenceRecorder::SequenceRecorder(SequenceRecorder&&) noexcept = default;
SequenceRecorder& SequenceRecorder::operator=(SequenceRecorder&&) noexcept = default;
SequenceRecorder::~SequenceRecorder() = default;

// The part network on one frame with a performer (the model loaded on the first call).
Status SequenceRecorder::AddPartEvidence(const ImageRgb8& image,
                                         const ImageGray8& mask,
                                         const Frame2d& paper,
                                         SequenceObservation* o) {
  if (part_model_ == nullptr) {
    StatusOr<PartEvidenceModel> model = PartEvidenceModel::Load(part_model_path_);
    if (!model.ok()) return model.status().WithContext("solver.sequence.part_evidence");
    part_model_ = std::make_unique<PartEvidenceModel>(std::move(model).value());
  }
  const PixelBox box{paper.box.x, paper.box.y, paper.box.width, paper.box.height};
  StatusOr<PartEvidence> evidence =
      part_model_->Run(image, box, part_model_->uses_silhouette() ? &mask : nullptr);
  if (!evidence.ok()) return evidence.status().WithContext(fmt::format("frame {}", o->frame));
  // The peaks are kept and the heatmaps dropped: the map is what the chain search reads.
  PartEvidence e = std::move(evidence).value();
  e.joint_heatmaps.clear();
  e.joint_heatmaps.shrink_to_fit();
  o->parts = std::make_shared<const PartEvidence>(std::move(e));
  return Status::Ok();
}

Status SequenceRecorder::Add(int frame,
                             const ImageRgb8& image,
                             const ImageGray8& mask,
                             const Frame2d& paper) {
  SequenceObservation o;
  o.frame = frame;
  if (paper.status == FrameStatus::kOk && !mask.empty()) {
    StatusOr<NormalizedSilhouette> n = NormalizeSilhouette(mask, normalized_height_px_);
    if (n.ok()) {
      o.status = FrameStatus::kOk;
      o.silhouette = std::move(n).value();
      o.paper_fit = paper.pose;
      if (image.width == mask.width && image.height == mask.height) {
        o.interior_edges = InteriorEdges(image, o.silhouette);
      }
      if (part_model_path_ != "none") {
        SILMOCAP_RETURN_IF_ERROR(AddPartEvidence(image, mask, paper, &o));
      }
    } else if (n.status().code() != StatusCode::kFailedPrecondition) {
      return n.status().WithContext(fmt::format("frame {}", frame));
    }
  }
  observations_.push_back(std::move(o));
  return Status::Ok();
}

StatusOr<SequenceTrack> TrackSequence(const std::vector<SequenceObservation>& observations,
                                      const SequenceSolverOptions& options,
                                      double fps,
                                      const std::vector<JointCues>& cues) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  const auto start = std::chrono::steady_clock::now();
  SequenceTrack track;
  track.fps = fps > 0.0 ? fps : 25.0;
  StatusOr<PosePrior2d> prior = ResolvePosePrior(options.sequence.pose_prior);
  if (!prior.ok()) return prior.status().WithContext("solver.sequence.pose_prior");
  track.prior = std::move(prior).value();
  Track2dCues track_cues;
  track_cues.sources = cues;
  if (std::any_of(observations.begin(), observations.end(), [](const SequenceObservation& o) {
        return o.parts != nullptr;
      })) {
    track_cues.sources.push_back(PartPeakCues(observations, options.sequence.part_evidence.model));
  }
  track.frames = TrackSequence2d(
      observations, options.fit2d, options.sequence.track, &track.prior, &track_cues);
  track.joint_cues = std::move(track_cues.paired);
  const BodyDimensions body = Fit2dModelBody(options.fit2d.torso_depth_ratio);
  const int n = static_cast<int>(track.frames.size());
  track.cues.resize(n);
  const std::vector<double> approach = ApproachRates(observations,
                                                     track.fps,
                                                     options.sequence.orientation.approach_window_s,
                                                     options.sequence.track.scale_percentile);
  track.occlusion.resize(n);
  track.silhouettes.resize(n);
  for (int t = 0; t < n; ++t) {
    const SequenceObservation& o = observations[t];
    if (track.frames[t].status == FrameStatus::kOk) {
      track.silhouettes[t] = o.silhouette;
      track.occlusion[t] = MeasureOcclusion(
          o.silhouette, o.interior_edges, track.frames[t].pose, options.fit2d.torso_depth_ratio);
    }
    track.cues[t] = CuesOf(track.frames, o, track.occlusion[t], t, track.fps, approach[t], body);
  }
  track.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return track;
}

StatusOr<std::vector<SolvedFrame>> SolveSequence3d(const SequenceTrack& track,
                                                   const std::vector<int>& keyframes,
                                                   const UserInputs& inputs,
                                                   const SequenceSolverOptions& options,
                                                   SequenceDecisions* decisions) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  const int n = static_cast<int>(track.frames.size());
  const BodyDimensions& body = options.lift3d.body;
  std::vector<OrientationConstraint> constraints;
  std::vector<const KeyframeInput*> stated;
  SILMOCAP_RETURN_IF_ERROR(StatementsPerFrame(inputs, n, &constraints, &stated));
  const std::vector<OrientationEstimate> orientation = InferOrientation(
      track.cues, constraints, options.fit2d.torso_depth_ratio, options.sequence.orientation);
  // Performer-sided 2D poses, the user's joints in place, and the sign inference's frames.
  std::vector<Pose2d> poses(n);
  std::vector<std::array<glm::dvec2, kNumJoints>> tracked_joints(n);
  std::vector<SignFrame> sign_frames(n);
  for (int t = 0; t < n; ++t) {
    if (track.frames[t].status != FrameStatus::kOk) continue;
    poses[t] = PerformerSided(track.frames[t].pose, orientation[t]);
    tracked_joints[t] = poses[t].joints_px;
    if (stated[t] != nullptr) RemeasureFromJoints(stated[t]->joints_px, body, &poses[t]);
    sign_frames[t] = SignFrameOf(poses[t], track.occlusion[t], orientation[t], stated[t]);
  }
  std::vector<bool> is_key(n, false);
  for (int k : keyframes) {
    if (k >= 0 && k < n) is_key[k] = true;
  }
  PropagateCorrections(is_key, stated, tracked_joints, body, &poses, &sign_frames);
  const std::vector<SegmentSigns> signs =
      InferDepthSigns(sign_frames, body, options.sequence.signs, &track.prior.joints3d);
  std::vector<SolvedFrame> out(n);
  for (int t = 0; t < n; ++t) {
    out[t] = LiftFrame(track.frames[t], poses[t], sign_frames[t], signs[t], orientation[t], body);
    out[t].keyframe = is_key[t];
  }
  if (decisions != nullptr) {
    decisions->orientation = orientation;
    decisions->signs = signs;
    decisions->cue_sides = CueSides(track, orientation);
  }
  if (options.refine.enabled) {
    SILMOCAP_ASSIGN_OR_RETURN(const RefineSummary summary,
                              RefineSolved(track, stated, orientation, signs, options, &out));
    if (decisions != nullptr) {
      decisions->refined = summary.frames > 0;
      decisions->refine = summary;
    }
  }
  return out;
}

}  // namespace silmocap
