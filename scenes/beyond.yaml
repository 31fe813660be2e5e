# Beyond the paper: crawling under a slab too low to bend under (ACCAD crawl clips, in the
# default data), a table high enough to bend under, and one path that jumps, bends and crawls.
# mocapnav batch scenes/beyond.yaml -o renders/beyond
name: beyond
description: "Crawl under a slab, bend under a table, and a composite with a jump, a bend and a crawl"
render:
  camera: demo
  size: [960, 540]
  spp: 4
  video: true
  strobe: 8
  overlays: [timeline, name, label]  # the behaviour bar, the scene name and the current label
scenarios:
  - scene: walk-crawl-walk.yaml
  - scene: bend-under-table.yaml
  - scene: composite-crawl.yaml
