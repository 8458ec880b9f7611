model:
  urdf: tests/data/gripper_arm.urdf
  root: base
  tip: gripper

trajectory:
  degree: 3
  control_points: 4
  cyclic: none

boundary:
  start: {joints: {shoulder: 0.0, elbow: 0.0}}
  end: {joints: {shoulder: 0.6, elbow: -0.4}}

duration: [0.05, 5.0]

cost: time

discretisation:
  method: safe
  grid: 15
  intervals: 5
  splits: 16
  form: natural

solver:
  tol: 1.0e-8
  max_iterations: 500
  margin: 1.0e-6

seed: 1
