model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole

walk:
  steps: 4
  turn: 0.1      # 5.7 degrees a step, 23 degrees over the walk

trajectory:
  degree: 3
  control_points: 7
  cyclic: mirror

boundary:
  start: {x: -0.05, y: -0.078, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}
  rest: true

duration: [0.05, 5.0]

contact:
  friction: 0.5
  normal_min: 50%
  sole: [[-0.04, -0.0315], [0.068, -0.0315], [0.068, 0.0415], [-0.04, 0.0415]]

swing:
  sole: [[-0.04, -0.0415], [0.068, -0.0415], [0.068, 0.0315], [-0.04, 0.0315]]
  clearance: 0.0
  lift: 0.015
  lift_window: [0.3, 0.7]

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
  max_iterations: 1500
  margin: 1.0e-6
  start: classical
  stall_change: 1.0e-5
  stall_hover: 1.0e-4
  stall_hover_below: 1.0e-3  # as models/hoap3/step5cm_physical.yaml

seed: 1
