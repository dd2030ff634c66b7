# Joint map for the Second Life skeleton of 60_01_scaled.bvh (same as the built-in "secondlife"
# map). The head joint has only the eyes below it, so the head segment runs neck -> head.
head_top: head
neck: neck
left_shoulder: lShldr
right_shoulder: rShldr
left_elbow: lForeArm
right_elbow: rForeArm
left_wrist: lHand
right_wrist: rHand
left_hip: lThigh
right_hip: rThigh
left_knee: lShin
right_knee: rShin
left_ankle: lFoot
right_ankle: rFoot
