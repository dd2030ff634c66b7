keyframes:
  - frame: 3
    orientation: backward-right
    directions:
      torso: away
      left_lower_leg: toward
    joints:
      neck: [10, 20]
      right_ankle: [-5.5, 470]
