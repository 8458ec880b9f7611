model:
  urdf: models/hoap3/hoap3.urdf
  root: stance_sole
  tip: swing_sole
  plane: sagittal

frames:
  stance_sole:
    parent: l_foot
    xyz: [0.0, 0.0, -0.04]
    rpy: [0.0, 0.0, 0.0]
  swing_sole:
    parent: r_foot
    xyz: [0.0, 0.0, -0.04]

trajectory:
  degree: 3
  control_points: 4
  cyclic: mirror

boundary:
  start: {x: -0.05, z: 0.0, pitch: 0.0}
  end: {x: 0.05, z: 0.0, pitch: 0.0}

duration: [0.01, 3.0]

zmp:
  x: [-0.04, 0.068]

cost: time

discretisation:
  method: safe
  grid: 15
  intervals: 5
  splits: 128
  form: natural

solver:
  tol: 1.0e-8
  max_iterations: 500
  restarts: 1
  margin: 1.0e-6

seed: 1
