model:
  urdf: models/test/arm3d.urdf
  root: base_link
  tip: tool

trajectory:
  degree: 3
  control_points: 6
  cyclic: none

boundary:
  start: {x: 0.3941, y: 0.2406, z: 0.2210, joints: {j1: 0.12}}
  end: {x: 0.2074, y: 0.4808, z: 0.3216}
  rest: true

duration: [0.05, 5.0]

cost: time

discretisation:
  method: safe
  grid: 15
  intervals: 5
  splits: 8
  form: taylor
  order: 4

solver:
  tol: 1.0e-8
  max_iterations: 1000
  margin: 1.0e-6
  start: classical
  stall_change: 1.0e-5
  stall_hover: 1.0e-4

seed: 1
