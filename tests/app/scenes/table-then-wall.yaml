# Two events close together (issue 35): a low table, 0.65 m clear and 1.0 m deep, then a
# 0.25 m wall 3.5 m further on, across the room. The plan sinks under the one and rises over
# the other; a motion that crawls through the wall must say so.
name: table-then-wall
description: "A low table, then a low wall 3.5 m on"
floor: {min: [-6, -3], max: [6, 3]}
start: {x: -5, y: 0, heading_deg: 0}
goal:  {x: 5, y: 0, heading_deg: 0}
obstacles:
  # The table top: underside 0.65 m.
  - box: {center: [-1.5, 0, 0.75], size: [1.0, 6.0, 0.2], yaw_deg: 0}
  # Its legs stand outside the walkable floor.
  - box: {center: [-1.5, 3.2, 0.325], size: [1.0, 0.2, 0.65], yaw_deg: 0}
  - box: {center: [-1.5, -3.2, 0.325], size: [1.0, 0.2, 0.65], yaw_deg: 0}
  # The wall, 3.5 m on.
  - box: {center: [2.0, 0, 0.125], size: [0.2, 6.0, 0.25], yaw_deg: 0}
seed: 1
expected: {behaviours: [walk, crawl, walk, jump, walk]}
