# Beyond the paper: a slab across the room, its underside at 0.70 m, 1.6 m deep: too low to
# bend under (the bend clips keep the head top above 0.75 m) and too deep and high to jump
# over, so the only way is to crawl. Behaviour sequence: walk, crawl, walk.
name: walk-crawl-walk
description: "A table-like slab across the room at 0.70 m: crawled under"
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0, heading_deg: 0}
goal:  {x: 4, y: 0, heading_deg: 0}
obstacles:
  # Underside 0.70 m: the crawl clips (ACCAD A11, A12) keep the head below 0.45 m.
  - box: {center: [0, 0, 0.8], size: [1.6, 6.0, 0.2], yaw_deg: 0}
  # Its legs stand outside the walkable floor.
  - box: {center: [0, 3.2, 0.35], size: [1.6, 0.2, 0.7], yaw_deg: 0}
  - box: {center: [0, -3.2, 0.35], size: [1.6, 0.2, 0.7], yaw_deg: 0}
seed: 1
expected: {behaviours: [walk, crawl, walk]}
