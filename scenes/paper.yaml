# The paper's four scenes (Sec. 7, Fig. 14-20), rendered for a viewer by the demo camera (a
# smoothed three-quarter follow: the walls and the beam are seen across, not end-on) with the
# cached renderer. The paper's own side view: --camera side (or camera: side here).
# ci/demo runs this batch: mocapnav batch scenes/paper.yaml -o renders
name: paper
description: "Arenas-Mena, Hayet and Esteves, Sec. 7: walk-around, walk-jump-walk, walk-bend-walk, composite"
render:
  camera: demo
  render_mode: cached  # static lighting cached once a scene; --render-mode full for every ray
  size: [960, 540]
  spp: 2
  denoise: true  # edge-aware: 2 spp denoised beat 4 (and 5) undenoised against a 256-spp reference
  video: true
  strobe: 8
  overlays: [timeline, name, label]  # the behaviour bar, the scene name and the current label
scenarios:
  - scene: walk-around.yaml
  - scene: walk-jump-walk.yaml
  - scene: walk-bend-walk.yaml
  - scene: composite.yaml
