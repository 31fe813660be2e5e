#!/usr/bin/env python3
"""Scenes at real scale (issue 36): N thin posts (0.1 x 0.1 x 2 m, turned at random) on a
square floor, start and goal at opposite corners.

    bench/scale/posts.py N [HALF_SIDE_M [MILESTONES]] > posts.yaml
    mocapnav run posts.yaml -o out --no-render --figures none   # prints audit= among its timings

posts.py 1000 writes the 1,000 posts on 100 x 100 m; posts.py 20000 112 8000 the 20,000 posts
on 224 x 224 m (the density of 4,000 on 100 x 100 m, which leaves a path) with a roadmap of
8,000 milestones. 20,000 on 100 x 100 m leave no gap the box model fits through.
"""
import random
import sys

n = int(sys.argv[1])
h = float(sys.argv[2]) if len(sys.argv) > 2 else 50.0
milestones = int(sys.argv[3]) if len(sys.argv) > 3 else 0
random.seed(7)
print('name: posts-%d-%gm' % (n, 2 * h))
print('description: "%d thin posts on a %g x %g m floor"' % (n, 2 * h, 2 * h))
print('floor: {min: [%g, %g], max: [%g, %g]}' % (-h, -h, h, h))
print('start: {x: %g, y: %g, heading_deg: 45}' % (-h + 1, -h + 1))
print('goal:  {x: %g, y: %g, heading_deg: 45}' % (h - 1, h - 1))
print('obstacles:')
k = 0
while k < n:
    x, y = random.uniform(-h + 2, h - 2), random.uniform(-h + 2, h - 2)
    if abs(x + h - 1) < 2 and abs(y + h - 1) < 2 or abs(x - h + 1) < 2 and abs(y - h + 1) < 2:
        continue  # the start and goal corners stay clear
    print('  - box: {center: [%.3f, %.3f, 1.0], size: [0.1, 0.1, 2.0], yaw_deg: %.1f}'
          % (x, y, random.uniform(0, 90)))
    k += 1
if milestones:
    print('planner: {milestones: %d}' % milestones)
print('seed: 1')
