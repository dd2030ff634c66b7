// The skeleton namings that `joint_map: auto` recognises, and the tolerant
// matching of their joint names against a BVH clip.
//
// A naming lists, for each model joint, the source joint names that stand for it, in order of
// preference ("NAME/end" = NAME's End Site). The same name can mean different joints in different
// namings (MotionBuilder's LeftShoulder is the clavicle, CMU's the shoulder joint), so a naming is
// matched as a whole, never joint by joint across namings.
//
// Matching ignores case, separators (_ - . space) and a namespace or prefix that every joint of
// the clip carries ("mixamorig:", "Bip01_"): `mixamorig:LeftUpLeg`, `left_up_leg` and `LEFTUPLEG`
// all match `LeftUpLeg`. A name of the clip that matches exactly (case-sensitively) wins over
// tolerant matches; two tolerant matches for one name are ambiguous and match nothing.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/body_model.h"
#include "core/bvh.h"

namespace silmocap {

struct JointNaming {
  std::string name;         // "cmu", "asf", "mobu", "biovision", "secondlife", "biped", "unreal"
  std::string description;  // one line for messages, e.g. "MotionBuilder/HumanIK (Mixamo)"
  // Source names per model joint (Joint order), most preferred first; empty for the pelvis
  // (the midpoint of the hips, as in every built-in naming).
  std::array<std::vector<std::string>, kNumJoints> candidates;
};

// Every built-in naming, in the order `auto` tries them.
const std::vector<JointNaming>& BuiltinNamings();
// The built-in naming called `name`, or nullptr.
const JointNaming* FindNaming(std::string_view name);
// "cmu, asf, mobu, ..." (for messages).
std::string NamingNames();

// Lower case without separators (_ - . space : |): the form names are compared in.
std::string NormalizeJointName(std::string_view name);
// The namespace or prefix that every joint name of `clip` carries and that matching ignores:
// the text up to the last ':' or '|' when all names share it ("mixamorig:"), else the longest
// common prefix that ends at a separator in every name ("Bip01_", or "Bip01" for a root "Bip01"
// above "Bip01 L Thigh"); "" if none. Needs two joints or more.
std::string IgnoredJointPrefix(const BvhClip& clip);

// A naming bound to one clip.
struct NamingMatch {
  const JointNaming* naming = nullptr;
  // The clip's own joint name for each model joint ("NAME" or "NAME/end"), "" where unmatched
  // and for the pelvis.
  std::array<std::string, kNumJoints> source;
  // Why a model joint found no match ("" when it did): "no joint 'LeftForeArm'", "'LeftLeg' is
  // not below 'LeftUpLeg'", ...
  std::array<std::string, kNumJoints> problem;
  int matched = 0;     // model joints matched, of kNumClickedJoints
  std::string prefix;  // IgnoredJointPrefix of the clip
  bool complete() const { return matched == kNumClickedJoints; }
};

// Matches every model joint of `naming` against `clip`, then checks the hierarchy: each limb's
// joints lie on one chain (hip above knee above ankle, shoulder above elbow above wrist), the
// head top below the neck, and left and right are different joints.
NamingMatch MatchNaming(const JointNaming& naming, const BvhClip& clip);

// Up to `count` joint names of `clip` closest to any of `wanted` (edit distance between
// normalised names, prefix ignored), best first; ties in file order.
std::vector<std::string> ClosestJointNames(const BvhClip& clip,
                                           const std::vector<std::string>& wanted,
                                           int count);

}  // namespace silmocap
