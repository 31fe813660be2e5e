# The paper's four scenes, small: the project's own image-regression baseline
# (tests/regression/baseline, compared by ci/test under every Embree ISA the CPU has).
# Regenerate: mocapnav batch scenes/paper-ci.yaml -o OUT && mocapnav compare
#   tests/regression/baseline OUT --accept
name: paper-ci
description: "The four paper scenes at 320x180, every 10th frame: the CI regression baseline"
render:
  camera: side
  body: capsules  # the baseline keeps the mannequin it was made with
  size: [320, 180]
  spp: 4
  frame_step: 10
  video: false
  strobe: 0
  contact_sheets: false
scenarios:
  - scene: walk-around.yaml
  - scene: walk-jump-walk.yaml
  - scene: walk-bend-walk.yaml
  - scene: composite.yaml
