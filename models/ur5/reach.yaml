# A UR5 (models/ur5/ur5_robot.urdf, example-robot-data's, unchanged) reaching from its usual
# "home" posture (tool pointing down in front of the base) to a point to its left and lower, as
# fast as its joint position, velocity and torque limits allow, at rest at both ends. Only the
# tool's position is prescribed at the end (its orientation is left free). The tutorial
# docs/BRING_YOUR_OWN_ROBOT.md explains every key. Plan and check it with
#   mkdir -p out
#   build/runtime/safeplan plan models/ur5/reach.yaml -o out/ur5_reach.json
#   build/runtime/safeplan verify out/ur5_reach.json > out/ur5_reach.verify.json
# (no kernels are linked in for this robot: the first plan compiles them just in time, docs/JIT.md).
model:
  urdf: ur5_robot.urdf          # relative to this file
  root: base_link               # fixed to the ground; gravity along -z of this frame
  tip: tool0                    # the flange frame; boundary poses are of this frame in base_link

# Cubic B-splines with six control points per joint; rest fixes the second and the
# second-to-last of each joint, the start posture the first.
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

# Certified over 10 time intervals, each bounded by order-4 Taylor forms over 8 sub-intervals
# (2 intervals certify too, a 0.2 % longer motion; 1 interval of 2 does not converge).
discretisation:
  method: safe
  grid: 15
  intervals: 10
  splits: 8
  form: taylor
  order: 4

# The safe solve starts where the classical one (15 nodes) ends; margin keeps every certified
# bound strictly inside its limit; the stall rule stops once the cost stops improving (over
# iterations within 1e-4 above the best feasible cost or 1e-3 below it).
solver:
  tol: 1.0e-8
  max_iterations: 1000
  margin: 1.0e-6
  start: classical
  stall_change: 1.0e-5
  stall_hover: 1.0e-4
  stall_hover_below: 1.0e-3

seed: 1
