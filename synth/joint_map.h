// Joint-name maps from a source BVH skeleton onto the 10-cylinder model, and the retargeting of
// one BVH frame onto a SkeletonPose.
//
// Mapping file format (YAML, one top-level mapping; see data/mocap/maps/ for examples):
//
//   # model joint: source joint
//   head_top: Head/end        # "NAME/end" = the End Site of joint NAME
//   neck: Neck
//   left_shoulder: LeftShoulder
//   ...                       # all 14 clicked joints of core/body_model.h are required
//   pelvis: Hips              # optional; default = the midpoint of the mapped hips
//
// Keys are core/body_model.h's JointName names; values are joint names of the source file
// (case-sensitive). Unknown keys, missing keys and non-string values are errors naming the file,
// line and key; a value naming a joint absent from the clip is reported by ResolveJointMap.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "core/body_model.h"
#include "core/bvh.h"
#include "core/pose.h"
#include "core/status.h"

namespace silmocap {

struct JointMap {
  std::string name;  // "cmu", "secondlife" or the mapping file's path
  // Source joint of each model joint, indexed by Joint: "NAME" or "NAME/end". Empty for the
  // pelvis means the midpoint of the left and right hips.
  std::array<std::string, kNumJoints> source;
  // Line of each entry in the mapping file (0 for built-in maps and absent entries), for errors.
  std::array<int, kNumJoints> line{};
};

// The built-in maps: "cmu" (131_xx: LeftHip/LeftKnee/LeftAnkle, Neck, Head/end, ...) and
// "secondlife" (60_01_scaled: lThigh/lShin/lFoot, neck, head, ...). kInvalidArgument otherwise.
StatusOr<JointMap> BuiltinJointMap(std::string_view name);
// Parses mapping-file text; `filename` prefixes errors ("map.yaml:7: ...").
StatusOr<JointMap> ParseJointMap(const std::string& text, const std::string& filename);
StatusOr<JointMap> LoadJointMapFile(const std::string& path);
// "auto" -> the first built-in map whose joints all exist in `clip` (kNotFound if none);
// "cmu" / "secondlife" -> that map; anything else -> a mapping file path.
StatusOr<JointMap> SelectJointMap(const std::string& spec,
                                  const BvhClip& clip,
                                  const std::string& clip_name);

// A map bound to one clip: joint indices in the clip.
struct ResolvedJointMap {
  std::array<int, kNumJoints> joint{};      // -1 for a pelvis given by the hips' midpoint
  std::array<bool, kNumJoints> end_site{};  // use the joint's End Site rather than the joint
};
// Errors (kNotFound) name the map (and its file:line) and the missing source joint.
StatusOr<ResolvedJointMap> ResolveJointMap(const JointMap& map,
                                           const BvhClip& clip,
                                           const std::string& clip_name);

// World positions (source units) of the 15 model joints in one BVH pose.
std::array<glm::dvec3, kNumJoints> MappedJointPositions(const BvhGlobalPose& pose,
                                                        const ResolvedJointMap& map);
// Torso + leg length of the source skeleton in its rest pose (source units): pelvis -> neck plus
// the mean of the two legs (hip -> knee -> ankle), between mapped joints. The head is left out
// because not every skeleton has a head-top point (the Second Life skeleton's head segment ends
// at the head joint, a fraction of a real head), so "model height / source standing height"
// is taken as (model torso + leg) / (source torso + leg).
double SourceTorsoAndLegLength(const BvhClip& clip, const ResolvedJointMap& map);

// Retargets mapped joint positions onto the model: segment directions joint to joint (torso:
// pelvis -> neck; head: neck -> head top), torso_left from the mean of the right->left hip and
// shoulder unit vectors made perpendicular to the torso, pelvis = mapped pelvis * scale.
// kDataLoss when two joints defining a direction coincide (message names the segment; `where`
// prefixes it).
StatusOr<SkeletonPose> RetargetJoints(const std::array<glm::dvec3, kNumJoints>& joints,
                                      double scale,
                                      const std::string& where);

}  // namespace silmocap
