# Paper Fig. 18-19: a high beam across the whole room, to pass under by bending.
# Behaviour sequence in the paper: walk, bend, walk.
name: walk-bend-walk
description: "A beam across the room at 1.15 m: passed under by bending (paper Fig. 18-19)"
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0, heading_deg: 0}
goal:  {x: 4, y: 0, heading_deg: 0}
obstacles:
  # Underside at 1.15 m: the head top (1.57 m for the CMU subject) must drop 0.42 m; the
  # bend clip 02_06 drops the head 0.63 m, the spine 0.53 m.
  - box: {center: [0, 0, 1.3], size: [0.3, 6.0, 0.3], yaw_deg: 0}
  # Its posts stand outside the walkable floor.
  - box: {center: [0, 3.2, 0.725], size: [0.2, 0.2, 1.45], yaw_deg: 0}
  - box: {center: [0, -3.2, 0.725], size: [0.2, 0.2, 1.45], yaw_deg: 0}
# The paper learns a roadmap for every query, even where the way is straight: so does this scene,
# so that its planning time compares with the paper's.
planner: {plain_sight: false}
seed: 1
expected: {behaviours: [walk, bend, walk]}
