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
//
// Built-in maps are the namings of synth/joint_namings.h (cmu, asf, mobu, biovision, secondlife,
// biped, unreal), matched against the clip's names ignoring case, separators and a namespace.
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
  std::string name;  // a built-in naming ("cmu", "mobu", ...) or the mapping file's path
  // How the map was chosen and bound to the clip, one line for the user (stderr): the naming,
  // the ignored prefix and the source joint of every model joint. Empty for mapping files.
  std::string selection;
  // Source joint of each model joint, indexed by Joint: "NAME" or "NAME/end". Empty for the
  // pelvis means the midpoint of the left and right hips.
  std::array<std::string, kNumJoints> source;
  // Line of each entry in the mapping file (0 for built-in maps and absent entries), for errors.
  std::array<int, kNumJoints> line{};
};

// A built-in naming with its preferred source name per joint, e.g. "cmu" (131_xx:
// LeftHip/LeftKnee/LeftAnkle, Neck, Head/end, ...) or "secondlife" (60_01_scaled:
// lThigh/lShin/lFoot, neck, head/end, ...). kInvalidArgument for other names.
StatusOr<JointMap> BuiltinJointMap(std::string_view name);
// Parses mapping-file text; `filename` prefixes errors ("map.yaml:7: ...").
StatusOr<JointMap> ParseJointMap(const std::string& text, const std::string& filename);
StatusOr<JointMap> LoadJointMapFile(const std::string& path);
// "auto" -> the first built-in naming (BuiltinNamings order) that matches every model joint of
// `clip`; kNotFound if none, naming the closest naming, its model joints without a match and
// the clip's names closest to what was expected. A built-in naming's name -> that naming bound
// to `clip` (the same error when it does not fit). Anything else -> a mapping file path.
// The map's `source` holds the clip's own spelling of each joint.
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
