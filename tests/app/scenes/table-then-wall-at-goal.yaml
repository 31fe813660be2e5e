# A landing with no room to walk out of it (issue 35): a low table, then a 0.25 m wall
# 0.5 m before the goal. No clip sequence lands and walks in 0.5 m: the run is refused.
# (no_motion), never shown ending in mid-air or past the goal.
name: table-then-wall-at-goal
description: "A low table, then a low wall 0.5 m before the goal"
floor: {min: [-6, -3], max: [6, 3]}
start: {x: -5, y: 0, heading_deg: 0}
goal:  {x: 5, y: 0, heading_deg: 0}
obstacles:
  # The table top: underside 0.65 m.
  - box: {center: [-1.5, 0, 0.75], size: [1.0, 6.0, 0.2], yaw_deg: 0}
  # Its legs stand outside the walkable floor.
  - box: {center: [-1.5, 3.2, 0.325], size: [1.0, 0.2, 0.65], yaw_deg: 0}
  - box: {center: [-1.5, -3.2, 0.325], size: [1.0, 0.2, 0.65], yaw_deg: 0}
  # The wall, 0.5 m before the goal.
  - box: {center: [4.5, 0, 0.125], size: [0.2, 6.0, 0.25], yaw_deg: 0}
seed: 1
expected: {behaviours: [walk, crawl, walk, jump, walk]}
