# A fixed-base 3-D arm (models/test/arm3d.urdf: five joints, revolute, prismatic and continuous,
# skewed axes) moving its tool from one point to another as fast as its joint, velocity and
# torque limits allow: no ZMP (the base is bolted down), no cyclic mirror, tip position only.
# The URDF path is relative to this file. Plan it with
#   safeplan plan models/test/arm3d_reach.yaml -o reach.json
# (no kernels are linked in for this arm: safeplan compiles them on first use, see docs/JIT.md).
model:
  urdf: arm3d.urdf
  root: base_link
  tip: tool

trajectory:
  degree: 3
  control_points: 4
  cyclic: none

# The tool position in the base frame, metres (orientation left free).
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
