# Paper Fig. 16-17: a low wall across the whole room, so the only way is over it.
# Behaviour sequence in the paper: walk, jump, walk.
name: walk-jump-walk
description: "A low wall across the room: jumped over (paper Fig. 16-17)"
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0, heading_deg: 0}
goal:  {x: 4, y: 0, heading_deg: 0}
obstacles:
  # 0.25 m high, 0.2 m thick: every jump example of the CMU data lifts the feet at least
  # 0.28 m (01_01 0.37, 02_04 0.48, 13_11 0.29, 13_13 0.48, 13_32 0.29, 16_01 0.28,
  # 16_02 0.33), so the clips can clear it.
  - box: {center: [0, 0, 0.125], size: [0.2, 6.0, 0.25], yaw_deg: 0}
# The paper learns a roadmap for every query, even where the way is straight: so does this scene,
# so that its planning time compares with the paper's.
planner: {plain_sight: false}
seed: 1
expected: {behaviours: [walk, jump, walk]}
