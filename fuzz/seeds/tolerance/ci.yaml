# Tolerances of the project's own image-regression check (tests/regression/run.sh): the
# built-in levels, except that stage timings are not compared. The baseline was rendered on
# a developer's machine and CI runs on others, where a slower stage is no regression.
defaults:
  timing_floor_s: 1.0e9
