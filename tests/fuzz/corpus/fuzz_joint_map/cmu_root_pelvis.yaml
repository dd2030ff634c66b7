# Example of a custom map for the CMU skeleton: the pelvis is the root joint "Hips" rather than
# the midpoint of the hips, and the neck is the base of the neck ("lowerneck").
head_top: Head/end
neck: lowerneck
pelvis: Hips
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
