# The reach of arm3d_reach.yaml as an arm would be asked to do it: from rest to rest (zero joint
# velocities at both ends), with the base joint's start posture given (j1 = 0.12 rad) besides the
# tool's start point. Plan it with
#   safeplan plan models/test/arm3d_reach_rest.yaml -o reach_rest.json
model:
  urdf: arm3d.urdf
  root: base_link
  tip: tool

# Six control points: rest fixes the second and the second-to-last of each joint.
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

# The safe solve starts from the classical one (15 nodes); from the random guess it needs more
# than 1000 iterations.
solver:
  tol: 1.0e-8
  max_iterations: 1000
  margin: 1.0e-6
  start: classical
  stall_change: 1.0e-5
  stall_hover: 1.0e-4

seed: 1
