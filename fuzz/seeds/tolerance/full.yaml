defaults:
  pixel_threshold: 0.02
  fail_fraction: {warn: 0.001, fail: 0.005}
  psnr_db: {warn: 35, fail: 28}
  ssim: {warn: 0.99, fail: 0.97}
  flip: {warn: 0.002, fail: 0.01}
  path_m: {warn: 0.01, fail: 0.05}
  joint_mm: {warn: 5, fail: 20}
  quality_relative: {warn: 0.05, fail: 0.25}
  stage_slowdown: {warn: 1.5}
  timing_floor_s: 0.05
  noise: {mode: auto, alpha: 0.01, pool_radius: 1, significant_fraction: {warn: 0.0002, fail: 0.0005}}
  masks: [[0, 0, 64, 16]]
scenarios:
  composite:
    ssim: {warn: 0.98, fail: 0.96}
overrides:
  - isa: avx512
    scenarios: [walk-around]
    set: {psnr_db: {warn: 33, fail: 26}}
  - machine: old-runner
    set: {flip: {warn: 0.004, fail: 0.02}}
