# Paper Fig. 14-15: a tall parallelepiped that can be neither jumped over nor passed under,
# so the planner walks around it. Behaviour sequence in the paper: walk.
name: walk-around
description: "A tall box in the middle of the room: walked around (paper Fig. 14-15)"
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0, heading_deg: 0}
goal:  {x: 4, y: 0, heading_deg: 0}
obstacles:
  # 1.0 m deep, 1.6 m wide, 2.0 m tall: higher than any jump (the shared clips lift the feet
  # 0.28-0.48 m) and lower than any bend could pass under.
  - box: {center: [0, 0, 1.0], size: [1.0, 1.6, 2.0], yaw_deg: 0}
# The paper learns a roadmap for every query, even where the way is straight: so does this scene,
# so that its planning time compares with the paper's.
planner: {plain_sight: false}
seed: 1
expected: {behaviours: [walk]}
