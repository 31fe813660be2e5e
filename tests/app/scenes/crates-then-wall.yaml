# Issue 35: twenty tall crates on a 20 x 12 m floor, then a low wall 1 m before the goal.
name: crates-then-wall
description: "Twenty tall crates, then a low wall 1 m before the goal"
floor: {min: [-10, -6], max: [10, 6]}
start: {x: -9, y: 0, heading_deg: 0}
goal:  {x: 9, y: 0, heading_deg: 0}
obstacles:
  - box: {center: [-2.79, -3.49, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 59}
  - box: {center: [-1.36, -4.30, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 8}
  - box: {center: [-1.48, 3.27, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 11}
  - box: {center: [-4.10, 1.27, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 85}
  - box: {center: [0.50, -1.03, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 88}
  - box: {center: [-6.39, 3.58, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 26}
  - box: {center: [-5.12, -3.82, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 28}
  - box: {center: [3.61, -3.19, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 52}
  - box: {center: [1.31, -1.28, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 49}
  - box: {center: [-6.18, -4.40, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 19}
  - box: {center: [3.33, 1.99, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 22}
  - box: {center: [0.47, 0.25, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 66}
  - box: {center: [-3.26, 4.80, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 11}
  - box: {center: [-1.56, 2.57, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 14}
  - box: {center: [-0.64, -4.61, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 60}
  - box: {center: [2.94, 0.73, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 28}
  - box: {center: [2.04, 0.94, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 52}
  - box: {center: [-1.07, 3.40, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 85}
  - box: {center: [-0.84, 1.64, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 5}
  - box: {center: [2.12, 1.47, 0.75], size: [0.8, 0.8, 1.5], yaw_deg: 89}
  # The low wall, 1 m before the goal, across the floor.
  - box: {center: [8.0, 0, 0.125], size: [0.2, 12.0, 0.25], yaw_deg: 0}
seed: 1
