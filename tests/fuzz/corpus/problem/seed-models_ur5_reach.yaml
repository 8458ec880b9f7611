model:
  urdf: models/ur5/ur5_robot.urdf          # relative to this file
  root: base_link               # fixed to the ground; gravity along -z of this frame
  tip: tool0                    # the flange frame; boundary poses are of this frame in base_link

trajectory:
  degree: 3
  control_points: 6
  cyclic: none

boundary:
  start:
    joints: {shoulder_pan_joint: 0.0, shoulder_lift_joint: -1.5708, elbow_joint: 1.5708,
             wrist_1_joint: -1.5708, wrist_2_joint: -1.5708, wrist_3_joint: 0.0}
  end: {x: 0.15, y: 0.45, z: 0.20}   # metres, in base_link
  rest: true                          # zero joint velocities at both ends

duration: [0.05, 5.0]                 # bounds on the motion's duration T, seconds

cost: time

discretisation:
  method: safe
  grid: 15
  intervals: 10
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
  stall_hover_below: 1.0e-3

seed: 1
