# Beyond the paper: the composite scene extended with a slab, so that one path jumps, bends and
# crawls. Heights as in walk-jump-walk (0.25 m wall), walk-bend-walk (beam underside 1.15 m)
# and walk-crawl-walk (slab underside 0.70 m). Behaviour sequence: walk, jump, walk, bend,
# walk, crawl, walk.
name: composite-crawl
description: "Low wall, high beam, low slab: jump, bend, crawl"
floor: {min: [-8, -3], max: [8, 3]}
start: {x: -7.5, y: 0, heading_deg: 0}
goal:  {x: 7.5, y: 0, heading_deg: 0}
obstacles:
  - box: {center: [-5, 0, 0.125], size: [0.2, 6.0, 0.25], yaw_deg: 0}
  - box: {center: [-2, 0, 1.3], size: [0.3, 6.0, 0.3], yaw_deg: 0}
  - box: {center: [-2, 3.2, 0.725], size: [0.2, 0.2, 1.45], yaw_deg: 0}
  - box: {center: [-2, -3.2, 0.725], size: [0.2, 0.2, 1.45], yaw_deg: 0}
  - box: {center: [3, 0, 0.8], size: [1.6, 6.0, 0.2], yaw_deg: 0}
  - box: {center: [3, 3.2, 0.35], size: [1.6, 0.2, 0.7], yaw_deg: 0}
  - box: {center: [3, -3.2, 0.35], size: [1.6, 0.2, 0.7], yaw_deg: 0}
seed: 1
expected: {behaviours: [walk, jump, walk, bend, walk, crawl, walk]}
