# A crawl, then a jump over a wall turned 10.7 degrees to the path (generated spacing-0123,
# seed 1): the walk's last step blended into the jump's run-up swung a toe 11 cm into the wall;
# the foot is now moved out across the wall's side.
name: table-then-angled-wall
description: "A low table, then a low wall turned to the path 3.3 m on"
floor: {min: [-6.397, -3.000], max: [6.397, 3.000]}
start: {x: -5.597, y: 0.238, heading_deg: -1.32}
goal:  {x: 5.597, y: -0.021, heading_deg: -1.32}
obstacles:
  - box: {center: [-1.897, 0.000, 0.654], size: [0.809, 7.000, 0.050], yaw_deg: 0.59}
  - box: {center: [1.897, 0.000, 0.131], size: [0.174, 7.105, 0.263], yaw_deg: 10.65}
seed: 840432
expected: {behaviours: [walk, crawl, walk, jump, walk]}
