# A crawl, then a bend close after it (generated spacing-0061, seed 1): a low table, then a
# beam at 1.04 m, 3.4 m of floor further on. Straight from getting up into the bend, the
# transition held the head up into the beam (6.6 cm); the crawl now ends a walk earlier.
name: table-then-beam
description: "A low table, then a beam 3.4 m on"
floor: {min: [-6.495, -3.000], max: [6.495, 3.000]}
start: {x: -5.695, y: 0.951, heading_deg: -1.67}
goal:  {x: 5.695, y: 0.619, heading_deg: -1.67}
obstacles:
  - box: {center: [-1.995, 0.000, 0.735], size: [1.039, 7.001, 0.120], yaw_deg: -0.77}
  - box: {center: [1.995, 0.000, 1.194], size: [0.207, 7.000, 0.300], yaw_deg: -0.22}
seed: 61238
expected: {behaviours: [walk, crawl, walk, bend, walk]}
