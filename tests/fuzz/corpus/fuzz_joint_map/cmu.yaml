# Joint map for the CMU skeleton of 131_01.bvh / 131_03.bvh (same as the built-in "cmu" map).
# Format: model joint (core/body_model.h names): source joint; "NAME/end" = NAME's End Site.
# Every joint but pelvis is required; without pelvis the midpoint of the two hips is used.
head_top: Head/end
neck: Neck            # shoulder height; lowerneck is the base of the neck
left_shoulder: LeftShoulder
right_shoulder: RightShoulder
left_elbow: LeftElbow
right_elbow: RightElbow
left_wrist: LeftWrist
right_wrist: RightWrist
left_hip: LeftHip
right_hip: RightHip
left_knee: LeftKnee
right_knee: RightKnee
left_ankle: LeftAnkle
right_ankle: RightAnkle
