// BVH (Biovision Hierarchy) motion files: reader and forward kinematics.
//
// Supported: any hierarchy with one ROOT, per-joint channel lists in any order (CMU files mix
// `Zrotation Yrotation Xrotation` and `Zrotation Xrotation Yrotation`), End Sites, LF or CRLF line
// ends, `#` comment lines, blank lines, tabs or spaces, "Frame Time:" / "FrameTime:" / "Frame
// time:". Malformed input gives a kDataLoss Status "file:line: expected X, found Y"; the reader
// never aborts.
//
// Conventions. A joint's local transform is T(offset + position channels) * R, where R is the
// product of its rotation channels in the order listed (`Zrotation Xrotation Yrotation` means
// R = Rz * Rx * Ry acting on column vectors), angles in degrees. Positions are in the file's own
// units (CMU's 131_xx are in inches / some scale; motion_source.h rescales by height).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/status.h"

namespace silmocap {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };
// "Xposition", ..., "Zrotation" (the spelling used in files).
std::string_view BvhChannelName(BvhChannel c);
// Parses a channel name (case-sensitive, as written by every exporter we know).
std::optional<BvhChannel> ParseBvhChannel(std::string_view name);

struct BvhJoint {
  std::string name;
  // Index of the parent in BvhClip::joints, -1 for the root. Parents precede children.
  int parent = -1;
  // Position of this joint in its parent's frame at rest (file units).
  glm::dvec3 offset{0.0};
  // Channels in file order.
  std::vector<BvhChannel> channels;
  // Index of this joint's first channel in a frame's values.
  int first_channel = 0;
  // End Site (a leaf point without channels) of this joint, in this joint's frame.
  bool has_end_site = false;
  glm::dvec3 end_site_offset{0.0};
};

struct BvhClip {
  std::vector<BvhJoint> joints;  // in file order (depth first; root first)
  int num_channels = 0;          // values per frame (sum of the joints' channel counts)
  int num_frames = 0;
  // num_frames * num_channels values, frame-major: frames[f * num_channels + c].
  std::vector<double> frames;
  double frame_time_s = 0.0;  // seconds between frames (> 0)

  // Index of the joint called `name`, if any.
  std::optional<int> FindJoint(std::string_view name) const;
  const double* FrameValues(int frame) const { return frames.data() + frame * num_channels; }
};

// Parses BVH text; `filename` prefixes error messages ("walk.bvh:12: ...").
StatusOr<BvhClip> ParseBvh(std::string_view text, const std::string& filename);
// Reads and parses a file (kNotFound when it cannot be opened).
StatusOr<BvhClip> ReadBvh(const std::string& path);

// Local (parent-relative) transforms of every joint for one frame.
struct BvhLocalPose {
  std::vector<glm::dvec3> translation;  // offset + position channels (file units)
  std::vector<glm::dquat> rotation;     // unit quaternions
};

// Global transforms: position of every joint (and End Site) and rotation of every joint's frame.
struct BvhGlobalPose {
  std::vector<glm::dvec3> position;
  std::vector<glm::dmat3> rotation;  // world_from_joint
  // World position of each joint's End Site (equals `position` for joints without one).
  std::vector<glm::dvec3> end_site;
};

// Rotation of one joint from its channel values (`values` points at the joint's first channel).
glm::dmat3 BvhJointRotation(const BvhJoint& joint, const double* values);
// Local pose of a frame (0 <= frame < num_frames; programmer error otherwise).
BvhLocalPose BvhLocalPoseAt(const BvhClip& clip, int frame);
// The rest pose: offsets, identity rotations.
BvhLocalPose BvhRestPose(const BvhClip& clip);
// Interpolates between two local poses of the same clip: translations linearly, rotations by
// shortest-path quaternion slerp; t in [0, 1].
BvhLocalPose InterpolateBvhPose(const BvhLocalPose& a, const BvhLocalPose& b, double t);
// Forward kinematics of a local pose (translations in file units, so positions are too).
BvhGlobalPose BvhForwardKinematics(const BvhClip& clip, const BvhLocalPose& local);
BvhGlobalPose BvhForwardKinematics(const BvhClip& clip, int frame);

// Rotation matrices about the coordinate axes (column-vector convention), angle in degrees.
glm::dmat3 BvhAxisRotation(BvhChannel axis, double angle_deg);
// Decomposes a rotation into the angles of `order` (three rotation channels, e.g. Z, X, Y) such
// that BvhAxisRotation(order[0], a[0]) * BvhAxisRotation(order[1], a[1]) *
// BvhAxisRotation(order[2], a[2]) == r. Angles in degrees; at gimbal lock the last angle is 0.
glm::dvec3 BvhEulerFromRotation(const glm::dmat3& r, const std::vector<BvhChannel>& order);

}  // namespace silmocap
