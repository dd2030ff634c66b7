// BVH export of 10-cylinder model motions (the solver's output, or a retargeted clip), readable by
// Blender's BVH importer and by core/bvh.h.
//
// Skeleton written (joint names are core/body_model.h's JointName names; metres; y up):
//   pelvis (ROOT, Xposition Yposition Zposition Zrotation Xrotation Yrotation)
//     left_hip -> left_knee -> left_ankle (End Site)      right_hip -> right_knee -> right_ankle
//     neck -> head_top (End Site)
//     left_shoulder -> left_elbow -> left_wrist (End Site)  right_shoulder -> ...
// every non-root joint with `Zrotation Xrotation Yrotation`. Rest pose: torso and head up (+y),
// the performer's left along +x (facing +z), arms and legs hanging down (-y). The root's rotation
// is the torso frame (x = torso_left, y = torso direction); each joint's rotation turns its rest
// bone onto the pose's segment direction (the smallest such rotation relative to the parent, so the
// twist about a limb axis, which the 10-cylinder model does not have, is zero). Shoulders hang off
// the pelvis at (+/-shoulder_offset, torso length, 0) so that they stay at the neck level along
// torso_left while the neck's own rotation turns only the head. Leaf joints (head_top, wrists,
// ankles) carry zero rotations and a short End Site continuing their segment, so that every bone
// has a length in Blender.
#pragma once

#include <string>
#include <vector>

#include "core/body_model.h"
#include "core/pose.h"
#include "core/status.h"

namespace silmocap {

// Writes `poses` (one per frame, y-up world or camera frame, metres) of a body as a BVH file at
// `fps` frames per second, atomically (temporary file + rename). Errors: empty `poses`, fps <= 0,
// an invalid body, non-finite or degenerate pose vectors, or an I/O failure.
Status WriteModelBvh(const std::string& path,
                     const std::vector<SkeletonPose>& poses,
                     const BodyDimensions& body,
                     double fps);

// Reads a file written by WriteModelBvh back into poses (segment directions from the BVH forward
// kinematics; torso_left from the root's rotation). If `body` is not null it receives the segment
// lengths and shoulder/hip offsets stored in the file; diameters, which a BVH does not hold, are
// Table 1's for the file's height. `fps` (optional) receives 1 / frame time. Errors: unreadable or
// malformed BVH, or a skeleton without the joints listed above (kDataLoss naming the joint).
StatusOr<std::vector<SkeletonPose>> ReadModelBvh(const std::string& path,
                                                 BodyDimensions* body,
                                                 double* fps = nullptr);

}  // namespace silmocap
