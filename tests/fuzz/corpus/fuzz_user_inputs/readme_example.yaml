keyframes:
  - frame: 0
    orientation: left            # left | right | backward-left | backward-right | forward-left | forward-right
    directions: {left_upper_arm: toward, right_lower_leg: away}
    joints: {left_wrist: [312.5, 200.0]}   # a highly occluded joint, pixels
  - frame: 12
    directions: {left_upper_arm: away}
