model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole

trajectory:
  degree: 3
  control_points: 6
  cyclic: periodic

boundary:
  start: {x: -0.05, y: -0.078, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}

duration: [0.2, 2.0]

contact:
  friction: 0.5
  normal_min: 50%
  sole: [[-0.04, -0.0315], [0.068, -0.0315], [0.068, 0.0415], [-0.04, 0.0415]]

cost: time

discretisation:
  method: classical
  grid: 15

solver:
  tol: 1.0e-8
  max_iterations: 500

seed: 1
