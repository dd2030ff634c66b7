#include "core/bvh_writer.h"

#include <array>
#include <cmath>
#include <iterator>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "core/bvh.h"
#include "core/file_io.h"
#include "core/frame_records.h"

namespace silmocap {
namespace {

// One joint of the written skeleton.
struct ModelJoint {
  Joint joint;
  int parent;          // index in kModelJoints, -1 for the root
  int driven_segment;  // Segment whose direction this joint's rotation sets, -1 for none
  double rest_dir_y;   // rest direction of that segment: +1 up, -1 down (0 for none)
};

// Depth-first order, as written; see the header for the layout.
constexpr int kNone = -1;
constexpr std::array<ModelJoint, kNumJoints> kModelJoints = {{
    {Joint::kPelvis, -1, kNone, 0.0},
    {Joint::kLeftHip, 0, static_cast<int>(Segment::kLeftUpperLeg), -1.0},
    {Joint::kLeftKnee, 1, static_cast<int>(Segment::kLeftLowerLeg), -1.0},
    {Joint::kLeftAnkle, 2, kNone, 0.0},
    {Joint::kRightHip, 0, static_cast<int>(Segment::kRightUpperLeg), -1.0},
    {Joint::kRightKnee, 4, static_cast<int>(Segment::kRightLowerLeg), -1.0},
    {Joint::kRightAnkle, 5, kNone, 0.0},
    {Joint::kNeck, 0, static_cast<int>(Segment::kHead), 1.0},
    {Joint::kHeadTop, 7, kNone, 0.0},
    {Joint::kLeftShoulder, 0, static_cast<int>(Segment::kLeftUpperArm), -1.0},
    {Joint::kLeftElbow, 9, static_cast<int>(Segment::kLeftLowerArm), -1.0},
    {Joint::kLeftWrist, 10, kNone, 0.0},
    {Joint::kRightShoulder, 0, static_cast<int>(Segment::kRightUpperArm), -1.0},
    {Joint::kRightElbow, 12, static_cast<int>(Segment::kRightLowerArm), -1.0},
    {Joint::kRightWrist, 13, kNone, 0.0},
}};

bool IsLeaf(Joint j) {
  return j == Joint::kHeadTop || j == Joint::kLeftWrist || j == Joint::kRightWrist ||
         j == Joint::kLeftAnkle || j == Joint::kRightAnkle;
}

// Rest offset of a joint from its parent (metres, rest frame).
glm::dvec3 RestOffset(Joint j, const BodyDimensions& body) {
  const double t = body.length(Segment::kTorso);
  switch (j) {
    case Joint::kPelvis:
      return {0, 0, 0};
    case Joint::kLeftHip:
      return {body.hip_offset_m, 0, 0};
    case Joint::kRightHip:
      return {-body.hip_offset_m, 0, 0};
    case Joint::kLeftKnee:
      return {0, -body.length(Segment::kLeftUpperLeg), 0};
    case Joint::kRightKnee:
      return {0, -body.length(Segment::kRightUpperLeg), 0};
    case Joint::kLeftAnkle:
      return {0, -body.length(Segment::kLeftLowerLeg), 0};
    case Joint::kRightAnkle:
      return {0, -body.length(Segment::kRightLowerLeg), 0};
    case Joint::kNeck:
      return {0, t, 0};
    case Joint::kHeadTop:
      return {0, body.length(Segment::kHead), 0};
    case Joint::kLeftShoulder:
      return {body.shoulder_offset_m, t, 0};
    case Joint::kRightShoulder:
      return {-body.shoulder_offset_m, t, 0};
    case Joint::kLeftElbow:
      return {0, -body.length(Segment::kLeftUpperArm), 0};
    case Joint::kRightElbow:
      return {0, -body.length(Segment::kRightUpperArm), 0};
    case Joint::kLeftWrist:
      return {0, -body.length(Segment::kLeftLowerArm), 0};
    case Joint::kRightWrist:
      return {0, -body.length(Segment::kRightLowerArm), 0};
  }
  return {0, 0, 0};
}

// Smallest rotation taking unit `from` onto unit `to` (Rodrigues). For opposite vectors any half
// turn about an axis perpendicular to `from` will do; `from` is +/-y here, so x is used.
glm::dmat3 RotationFromTo(const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 axis = glm::cross(from, to);
  const double s = glm::length(axis);
  const double c = glm::dot(from, to);
  if (s < 1e-12) {
    if (c > 0.0) return glm::dmat3(1.0);
    return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -1));
  }
  const glm::dvec3 k = axis / s;
  // R = c I + s [k]x + (1 - c) k k^T; glm matrices are built column by column.
  glm::dmat3 r;
  for (int col = 0; col < 3; ++col) {
    glm::dvec3 e(0.0);
    e[col] = 1.0;
    r[col] = c * e + s * glm::cross(k, e) + (1.0 - c) * k * glm::dot(k, e);
  }
  return r;
}

bool Finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

const std::vector<BvhChannel> kZxy = {
    BvhChannel::kZrotation, BvhChannel::kXrotation, BvhChannel::kYrotation};

// Global rotations (world_from_joint) of the 15 written joints for one pose.
StatusOr<std::array<glm::dmat3, kNumJoints>> JointRotations(const SkeletonPose& pose, int frame) {
  std::array<glm::dmat3, kNumJoints> g{};
  for (int i = 0; i < kNumSegments; ++i) {
    if (!Finite(pose.direction[i]) || glm::length(pose.direction[i]) < 1e-9) {
      return InvalidArgument(
          "pose {}: direction of {} is zero or not finite", frame, SegmentName(SegmentAt(i)));
    }
  }
  const glm::dvec3 up = glm::normalize(pose.direction[Index(Segment::kTorso)]);
  glm::dvec3 left = pose.torso_left - glm::dot(pose.torso_left, up) * up;
  if (!Finite(left) || glm::length(left) < 1e-9) {
    return InvalidArgument("pose {}: torso_left is zero, not finite or parallel to the torso",
                           frame);
  }
  left = glm::normalize(left);
  // Root frame: x = left, y = torso direction, z = x cross y (the facing direction).
  g[0] = glm::dmat3(left, up, glm::cross(left, up));
  for (size_t i = 1; i < kModelJoints.size(); ++i) {
    const ModelJoint& mj = kModelJoints[i];
    const glm::dmat3& parent = g[mj.parent];
    if (mj.driven_segment == kNone) {
      g[i] = parent;
      continue;
    }
    const glm::dvec3 dir_world = glm::normalize(pose.direction[mj.driven_segment]);
    const glm::dvec3 dir_parent = glm::transpose(parent) * dir_world;
    g[i] = parent * RotationFromTo(glm::dvec3(0, mj.rest_dir_y, 0), dir_parent);
  }
  return g;
}

std::string Vec(const glm::dvec3& v) { return fmt::format("{:.8f} {:.8f} {:.8f}", v.x, v.y, v.z); }

}  // namespace

Status WriteModelBvh(const std::string& path,
                     const std::vector<SkeletonPose>& poses,
                     const BodyDimensions& body,
                     double fps) {
  if (poses.empty()) return InvalidArgument("{}: no poses to write", path);
  if (!(fps > 0.0) || !std::isfinite(fps))
    return InvalidArgument("{}: fps = {}: must be > 0", path, fps);
  SILMOCAP_RETURN_IF_ERROR(body.Validate().WithContext(path));

  // Hierarchy. Depth-first order of kModelJoints lets us close braces by walking parent links.
  const double end_site_m = 0.05 * body.Height();
  // fmt::format_to rather than std::string operator+ chains, which trip GCC 12's -Wrestrict
  // false positive.
  fmt::memory_buffer text;
  fmt::format_to(std::back_inserter(text), "HIERARCHY\n");
  std::vector<int> open;  // stack of open joints
  auto close = [&]() {
    open.pop_back();
    fmt::format_to(std::back_inserter(text), "{:{}}}}\n", "", open.size() * 2);
  };
  for (size_t i = 0; i < kModelJoints.size(); ++i) {
    const ModelJoint& mj = kModelJoints[i];
    while (!open.empty() && open.back() != mj.parent) close();
    const std::string indent(open.size() * 2, ' ');
    fmt::format_to(std::back_inserter(text),
                   "{}{} {}\n{}{{\n{}  OFFSET {}\n",
                   indent,
                   mj.parent < 0 ? "ROOT" : "JOINT",
                   JointName(mj.joint),
                   indent,
                   indent,
                   Vec(RestOffset(mj.joint, body)));
    fmt::format_to(std::back_inserter(text),
                   "{}  CHANNELS {}\n",
                   indent,
                   mj.parent < 0 ? "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
                                 : "3 Zrotation Xrotation Yrotation");
    if (IsLeaf(mj.joint)) {
      // Continue the segment: the leaf's rest bone has the direction of its parent's bone.
      const double dir_y = kModelJoints[mj.parent].rest_dir_y;
      fmt::format_to(std::back_inserter(text),
                     "{0}  End Site\n{0}  {{\n{0}    OFFSET {1}\n{0}  }}\n",
                     indent,
                     Vec(glm::dvec3(0, dir_y * end_site_m, 0)));
    }
    open.push_back(static_cast<int>(i));
  }
  while (!open.empty()) close();
  fmt::format_to(std::back_inserter(text),
                 "MOTION\nFrames: {}\nFrame Time: {:.8f}\n",
                 poses.size(),
                 1.0 / fps);

  SILMOCAP_ASSIGN_OR_RETURN(auto writer, AtomicFileWriter::Open(path));
  SILMOCAP_RETURN_IF_ERROR(writer->Write(fmt::to_string(text)));
  for (size_t f = 0; f < poses.size(); ++f) {
    const SkeletonPose& pose = poses[f];
    if (!Finite(pose.pelvis)) return InvalidArgument("{}: pose {}: pelvis not finite", path, f);
    SILMOCAP_ASSIGN_OR_RETURN(auto g, JointRotations(pose, static_cast<int>(f)));
    fmt::memory_buffer line;
    fmt::format_to(std::back_inserter(line), "{}", Vec(pose.pelvis));
    for (size_t i = 0; i < kModelJoints.size(); ++i) {
      const int parent = kModelJoints[i].parent;
      const glm::dmat3 local = parent < 0 ? g[i] : glm::transpose(g[parent]) * g[i];
      const glm::dvec3 zxy = BvhEulerFromRotation(local, kZxy);
      fmt::format_to(std::back_inserter(line), " {}", Vec(zxy));
    }
    SILMOCAP_RETURN_IF_ERROR(writer->WriteLine(fmt::to_string(line)));
  }
  return writer->Commit();
}

StatusOr<std::vector<SkeletonPose>> ReadModelBvh(const std::string& path,
                                                 BodyDimensions* body,
                                                 double* fps) {
  SILMOCAP_ASSIGN_OR_RETURN(BvhClip clip, ReadBvh(path));
  // Index in `clip` of each model joint, checking the hierarchy is the one WriteModelBvh writes.
  std::array<int, kNumJoints> index{};
  for (const ModelJoint& mj : kModelJoints) {
    const std::optional<int> j = clip.FindJoint(JointName(mj.joint));
    if (!j) return DataLoss("{}: not a model BVH: no joint '{}'", path, JointName(mj.joint));
    index[Index(mj.joint)] = *j;
    const int parent = clip.joints[*j].parent;
    const std::string expected_parent =
        mj.parent < 0 ? "" : std::string(JointName(kModelJoints[mj.parent].joint));
    const std::string actual_parent = parent < 0 ? "" : clip.joints[parent].name;
    if (expected_parent != actual_parent) {
      return DataLoss("{}: not a model BVH: joint '{}' has parent '{}', expected '{}'",
                      path,
                      JointName(mj.joint),
                      actual_parent,
                      expected_parent);
    }
  }
  if (body != nullptr) {
    auto len = [&](Joint j) { return glm::length(clip.joints[index[Index(j)]].offset); };
    const double height =
        len(Joint::kHeadTop) + len(Joint::kNeck) + len(Joint::kLeftKnee) + len(Joint::kLeftAnkle);
    if (!(height > 0.0)) return DataLoss("{}: model BVH with zero height", path);
    *body = Table1Body(height);
    body->length_m[Index(Segment::kHead)] = len(Joint::kHeadTop);
    body->length_m[Index(Segment::kTorso)] = len(Joint::kNeck);
    body->length_m[Index(Segment::kLeftUpperArm)] = len(Joint::kLeftElbow);
    body->length_m[Index(Segment::kLeftLowerArm)] = len(Joint::kLeftWrist);
    body->length_m[Index(Segment::kRightUpperArm)] = len(Joint::kRightElbow);
    body->length_m[Index(Segment::kRightLowerArm)] = len(Joint::kRightWrist);
    body->length_m[Index(Segment::kLeftUpperLeg)] = len(Joint::kLeftKnee);
    body->length_m[Index(Segment::kLeftLowerLeg)] = len(Joint::kLeftAnkle);
    body->length_m[Index(Segment::kRightUpperLeg)] = len(Joint::kRightKnee);
    body->length_m[Index(Segment::kRightLowerLeg)] = len(Joint::kRightAnkle);
    body->shoulder_offset_m = std::abs(clip.joints[index[Index(Joint::kLeftShoulder)]].offset.x);
    body->hip_offset_m = len(Joint::kLeftHip);
  }
  if (fps != nullptr) *fps = 1.0 / clip.frame_time_s;
  std::vector<SkeletonPose> poses;
  poses.reserve(clip.num_frames);
  for (int f = 0; f < clip.num_frames; ++f) {
    const BvhGlobalPose g = BvhForwardKinematics(clip, f);
    auto pos = [&](Joint j) { return g.position[index[Index(j)]]; };
    SkeletonPose pose;
    pose.pelvis = pos(Joint::kPelvis);
    for (int s = 0; s < kNumSegments; ++s) {
      const glm::dvec3 d = pos(DistalJoint(SegmentAt(s))) - pos(ProximalJoint(SegmentAt(s)));
      if (!(glm::length(d) > 0.0)) {
        return DataLoss(
            "{}: frame {}: segment {} has zero length", path, f, SegmentName(SegmentAt(s)));
      }
      pose.direction[s] = glm::normalize(d);
    }
    pose.torso_left = g.rotation[index[Index(Joint::kPelvis)]][0];
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace silmocap
