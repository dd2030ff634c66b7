#!/usr/bin/python3
"""Writes data/mocap/namings/*.bvh: the first frames of data/mocap/131_01.bvh with its joints
renamed into the skeleton namings that `joint_map: auto` recognises (synth/joint_namings.h).
The motion numbers are copied unchanged, so every file must retarget to exactly the poses of the
source clip (synth/motion_source_test.cc checks this).

  scripts/make_naming_clips.py          rewrite the files (deterministic: same bytes every run)

Variants:
  mobu       MotionBuilder/HumanIK names of the CMU MotionBuilder-friendly release, with a T-pose
             prepended as frame 0, as that release and Mixamo exports have.
  mixamo     the same names with the `mixamorig:` namespace, and the head's End Site turned into
             a joint `mixamorig:HeadTop_End` (3 rotation channels, always 0), as in Mixamo rigs.
  biovision  Biovision names (LeftUpArm, LeftLowArm, LeftHand, LeftHip, LeftKnee, LeftAnkle).
  asf        CMU's ASF bone names (lhumerus, lradius, lwrist, lfemur, ltibia, lfoot, upperneck).
  biped      3ds Max Biped names with the `Bip01_` prefix (Bip01_L_UpperArm, Bip01_L_Thigh, ...).
  unreal     Epic/Unreal mannequin names (upperarm_l, lowerarm_l, hand_l, thigh_l, calf_l, ...).
"""
import math
import os
import re
import sys

FRAMES = 24  # source frames copied (0.2 s at 120 fps): small, and enough motion to compare

# 131_01 joint -> new name, per variant. Every one of the 31 joints is renamed.
CMU = ["Hips", "LHipJoint", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "RHipJoint",
       "RightHip", "RightKnee", "RightAnkle", "RightToe", "lowerback", "Chest", "Chest2",
       "lowerneck", "Neck", "Head", "LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist",
       "lhand", "LFingers", "LThumb", "RightCollar", "RightShoulder", "RightElbow", "RightWrist",
       "rhand", "RFingers", "RThumb"]

MOBU = ["Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RHipJoint",
        "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase", "LowerBack", "Spine", "Spine1",
        "Neck", "Neck1", "Head", "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
        "LeftFingerBase", "LeftHandIndex1", "LThumb", "RightShoulder", "RightArm",
        "RightForeArm", "RightHand", "RightFingerBase", "RightHandIndex1", "RThumb"]

# Mixamo has Spine, Spine1, Spine2 and a single Neck: CMU's upper neck (the model's neck, at
# shoulder height) becomes Neck, the lower neck Spine3.
MIXAMO = ["mixamorig:" + n for n in
          ["Hips", "LeftHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
           "RightHipJoint", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase", "Spine",
           "Spine1", "Spine2", "Spine3", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm",
           "LeftHand", "LeftHandMiddle1", "LeftHandIndex1", "LeftHandThumb1", "RightShoulder",
           "RightArm", "RightForeArm", "RightHand", "RightHandMiddle1", "RightHandIndex1",
           "RightHandThumb1"]]

BIOVISION = ["Hips", "LeftHipJoint", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe",
             "RightHipJoint", "RightHip", "RightKnee", "RightAnkle", "RightToe", "Abdomen",
             "Chest", "Chest2", "LowerNeck", "Neck", "Head", "LeftCollar", "LeftUpArm",
             "LeftLowArm", "LeftHand", "LeftPalm", "LeftFingers", "LeftThumb", "RightCollar",
             "RightUpArm", "RightLowArm", "RightHand", "RightPalm", "RightFingers", "RightThumb"]

ASF = ["root", "lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes", "rhipjoint", "rfemur",
       "rtibia", "rfoot", "rtoes", "lowerback", "upperback", "thorax", "lowerneck", "upperneck",
       "head", "lclavicle", "lhumerus", "lradius", "lwrist", "lhand", "lfingers", "lthumb",
       "rclavicle", "rhumerus", "rradius", "rwrist", "rhand", "rfingers", "rthumb"]

BIPED = ["Bip01_" + n for n in
         ["Pelvis", "L_HipJoint", "L_Thigh", "L_Calf", "L_Foot", "L_Toe0", "R_HipJoint",
          "R_Thigh", "R_Calf", "R_Foot", "R_Toe0", "Spine", "Spine1", "Spine2", "Spine3", "Neck",
          "Head", "L_Clavicle", "L_UpperArm", "L_Forearm", "L_Hand", "L_Finger0", "L_Finger1",
          "L_Finger2", "R_Clavicle", "R_UpperArm", "R_Forearm", "R_Hand", "R_Finger0",
          "R_Finger1", "R_Finger2"]]

UNREAL = ["pelvis", "hipjoint_l", "thigh_l", "calf_l", "foot_l", "ball_l", "hipjoint_r",
          "thigh_r", "calf_r", "foot_r", "ball_r", "spine_01", "spine_02", "spine_03", "spine_04",
          "neck_01", "head", "clavicle_l", "upperarm_l", "lowerarm_l", "hand_l", "middle_01_l",
          "middle_02_l", "thumb_01_l", "clavicle_r", "upperarm_r", "lowerarm_r", "hand_r",
          "middle_01_r", "middle_02_r", "thumb_01_r"]

VARIANTS = {"mobu": MOBU, "mixamo": MIXAMO, "biovision": BIOVISION, "asf": ASF, "biped": BIPED,
            "unreal": UNREAL}


def split(text):
    hierarchy, motion = text.split("MOTION", 1)
    lines = motion.strip("\r\n").splitlines()
    assert lines[0].startswith("Frames:") and lines[1].startswith("Frame Time:")
    return hierarchy, lines[1], [l.strip() for l in lines[2:] if l.strip()]


def rename(hierarchy, names):
    mapping = dict(zip(CMU, names))
    seen = []

    def sub(m):
        seen.append(m.group(2))
        return m.group(1) + mapping[m.group(2)]

    out = re.sub(r"^(\s*(?:ROOT|JOINT) )(\S+)", sub, hierarchy, flags=re.M)
    assert seen == CMU, seen
    return out


def channels_through(hierarchy, joint):
    """Channels in file order up to and including `joint`'s."""
    total = 0
    for m in re.finditer(r"^\s*(ROOT|JOINT) (\S+)|^\s*CHANNELS (\d+)", hierarchy, flags=re.M):
        if m.group(3):
            total += int(m.group(3))
            if current == joint:
                return total
        else:
            current = m.group(2)
    raise ValueError(joint)


def head_top_joint(hierarchy, frames):
    """Turns the Head's End Site into a joint HeadTop_End with three zero rotation channels."""
    head = "mixamorig:Head"
    at = channels_through(hierarchy, head)
    m = re.search(r"(JOINT " + re.escape(head) + r"\r?\n(\s*)\{.*?)(\r?\n)(\s*)End Site\r?\n\s*\{"
                  r"\r?\n\s*OFFSET ([^\r\n]+)\r?\n\s*\}", hierarchy, flags=re.S)
    nl, ind = m.group(3), m.group(4)
    joint = (f"{ind}JOINT mixamorig:HeadTop_End{nl}{ind}{{{nl}{ind}\tOFFSET {m.group(5)}{nl}"
             f"{ind}\tCHANNELS 3 Zrotation Xrotation Yrotation{nl}{ind}\tEnd Site{nl}{ind}\t{{"
             f"{nl}{ind}\t\tOFFSET 0.00000 0.00000 0.00000{nl}{ind}\t}}{nl}{ind}}}")
    hierarchy = hierarchy[:m.start()] + m.group(1) + nl + joint + hierarchy[m.end():]
    frames = [" ".join(f.split()[:at] + ["0.0000"] * 3 + f.split()[at:]) for f in frames]
    return hierarchy, frames


def joints(hierarchy):
    """CMU joint name -> (first channel index, channel names, OFFSET), in file order."""
    out, total, current = {}, 0, None
    for m in re.finditer(r"^\s*(?:(ROOT|JOINT) (\S+)|OFFSET (.+?)\s*$|CHANNELS \d+ (.+?)\s*$|"
                         r"(End Site))", hierarchy, flags=re.M):
        if m.group(2):
            current = m.group(2)
        elif m.group(5):
            current = None  # the End Site's OFFSET belongs to no joint
        elif m.group(3) and current:
            out[current] = [0, [], [float(v) for v in m.group(3).split()]]
        elif m.group(4):
            out[current][0] = total
            out[current][1] = m.group(4).split()
            total += len(out[current][1])
    return out


def t_pose(hierarchy, frame):
    """Frame 0's root position, arms straight out sideways, legs straight down.

    The CMU skeleton's rest pose has the arms hanging and the legs apart, so the pose is made by
    rotating each shoulder and hip about the z axis (the skeleton faces +z): the child joint's
    rest offset turns onto +x / -x (arms) or -y (legs)."""
    info = joints(hierarchy)
    values = frame.split()
    values = values[:3] + ["0.0000"] * (len(values) - 3)

    def set_z(joint, degrees):
        first, channels, _ = info[joint]
        values[first + channels.index("Zrotation")] = "%.4f" % degrees

    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        ox, oy = info[side + "Elbow"][2][:2]
        target = 0.0 if sign > 0 else 180.0
        set_z(side + "Shoulder", target - math.degrees(math.atan2(oy, ox)))
        kx, ky = info[side + "Knee"][2][:2]
        set_z(side + "Hip", -90.0 - math.degrees(math.atan2(ky, kx)))
    return " ".join(values)


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    with open(os.path.join(root, "data/mocap/131_01.bvh"), newline="") as f:
        hierarchy, frame_time, frames = split(f.read())
    out_dir = os.path.join(root, "data/mocap/namings")
    os.makedirs(out_dir, exist_ok=True)
    for variant, names in VARIANTS.items():
        h = rename(hierarchy, names)
        fr = frames[:FRAMES]
        if variant in ("mobu", "mixamo"):
            fr = [t_pose(hierarchy, fr[0])] + fr
        if variant == "mixamo":
            h, fr = head_top_joint(h, fr)
        text = h.replace("\r\n", "\n") + "MOTION\nFrames: %d\n%s\n" % (len(fr), frame_time)
        text += "\n".join(fr) + "\n"
        path = os.path.join(out_dir, "131_01_%s.bvh" % variant)
        with open(path, "w", newline="\n") as f:
            f.write(text)
        print("wrote %s (%d frames)" % (os.path.relpath(path, root), len(fr)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
