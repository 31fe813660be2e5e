# Beyond the paper: a slab across the room, its underside at 0.75 m, 1.6 m deep: too low to
# bend under and too deep and high to jump over, so the only way is to crawl. With
# --with-extra it is crawled on hands and knees (the SFU crawl, 0.65 m at its highest, has
# room); without, prone on the forearms (ACCAD). Behaviour sequence: walk, crawl, walk.
name: crawl-on-hands
description: "A table-like slab across the room at 0.75 m: crawled under, on hands and knees with the extra clips"
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0, heading_deg: 0}
goal:  {x: 4, y: 0, heading_deg: 0}
obstacles:
  # Underside 0.75 m.
  - box: {center: [0, 0, 0.85], size: [1.6, 6.0, 0.2], yaw_deg: 0}
  # Its legs stand outside the walkable floor.
  - box: {center: [0, 3.2, 0.375], size: [1.6, 0.2, 0.75], yaw_deg: 0}
  - box: {center: [0, -3.2, 0.375], size: [1.6, 0.2, 0.75], yaw_deg: 0}
seed: 1
expected: {behaviours: [walk, crawl, walk]}
