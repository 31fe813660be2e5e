# Beyond the paper: a table-like slab with its underside at 1.0 m, 1.2 m deep. The bend clips
# keep the head top below 1.0 m, so the character bends (or crouches) under it rather than
# crawling. Behaviour sequence: walk, bend, walk.
name: bend-under-table
description: "A slab across the room at 1.0 m: bent under, not crawled"
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0, heading_deg: 0}
goal:  {x: 4, y: 0, heading_deg: 0}
obstacles:
  - box: {center: [0, 0, 1.1], size: [1.2, 6.0, 0.2], yaw_deg: 0}
  - box: {center: [0, 3.2, 0.5], size: [1.2, 0.2, 1.0], yaw_deg: 0}
  - box: {center: [0, -3.2, 0.5], size: [1.2, 0.2, 1.0], yaw_deg: 0}
seed: 1
expected: {behaviours: [walk, bend, walk]}
