# A long table read from an OBJ file through VTK, placed at an angle: its top (1.15-1.2 m)
# is passed under by bending, its legs stand outside the walkable floor.
name: table-mesh
description: "A long table from an OBJ mesh, at 10 degrees: passed under"
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0.5, heading_deg: 0}
goal:  {x: 4, y: -0.5, heading_deg: 0}
obstacles:
  - mesh: {file: meshes/table.obj, position: [0, 0, 0], yaw_deg: 10, scale: 1.0}
seed: 3
expected: {behaviours: [walk, bend, walk]}
