# Paper Fig. 20: obstacles of several heights across the room: a low wall, a high beam and a
# low wall. Behaviour sequence in the paper: walk, jump, walk, bend, walk, jump, walk.
name: composite
description: "Low wall, high beam, low wall: jump, bend, jump (paper Fig. 20)"
floor: {min: [-6, -3], max: [6, 3]}
start: {x: -5.5, y: 0, heading_deg: 0}
goal:  {x: 5.5, y: 0, heading_deg: 0}
obstacles:
  # Heights as in walk-jump-walk (0.25 m walls) and walk-bend-walk (beam underside 1.15 m).
  - box: {center: [-3, 0, 0.125], size: [0.2, 6.0, 0.25], yaw_deg: 0}
  - box: {center: [0, 0, 1.3], size: [0.3, 6.0, 0.3], yaw_deg: 0}
  - box: {center: [0, 3.2, 0.725], size: [0.2, 0.2, 1.45], yaw_deg: 0}
  - box: {center: [0, -3.2, 0.725], size: [0.2, 0.2, 1.45], yaw_deg: 0}
  - box: {center: [3, 0, 0.125], size: [0.2, 6.0, 0.25], yaw_deg: 0}
# The paper learns a roadmap for every query, even where the way is straight: so does this scene,
# so that its planning time compares with the paper's.
planner: {plain_sight: false}
seed: 1
expected: {behaviours: [walk, jump, walk, bend, walk, jump, walk]}
