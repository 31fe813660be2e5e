# The default database config: the paper's 16 CMU clips, m = 500, 3 components.
labels: [walk, run, jump, bend]
clips: [02_01, 07_01, 07_04, 08_04, 12_01, 08_06, 02_03, 09_01, 09_11, 01_01, 02_04, 13_11, 13_13, 16_01, 16_02, 02_06]
all_extra_clips: true
m: 500
centre: largest-excursion
reference: floor
components: 3
variance_share: 0
neighbours: 3
behaviour_components: 2
reject_factor: 4
cutting:
  window_s: 2.0
  locomotion_step_s: 0.5
  max_locomotion_windows: 3
  jump_feet_rise_m: 0.15
  bend_head_drop_m: 0.3
  bend_feet_max_m: 0.2
  min_event_gap_s: 1.0
