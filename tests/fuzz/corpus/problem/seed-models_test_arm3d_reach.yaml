model:
  urdf: models/test/arm3d.urdf
  root: base_link
  tip: tool

trajectory:
  degree: 3
  control_points: 4
  cyclic: none

boundary:
  start: {x: 0.3941, y: 0.2406, z: 0.2210}
  end: {x: 0.2074, y: 0.4808, z: 0.3216}

duration: [0.05, 5.0]

cost: time

discretisation:
  method: safe
  grid: 15
  intervals: 5
  splits: 32
  form: natural

solver:
  tol: 1.0e-8
  max_iterations: 500
  margin: 1.0e-6

seed: 1
