# The 5 cm sagittal step of step5cm.yaml, with the soles given as frames of the problem file
# instead of the URDF's l_sole and r_sole links: how to plan for a URDF that has no sole links
# without editing it. Each frame is a massless link on a fixed joint, here 0.04 m below the
# ankle (the foot link), exactly where hoap3.urdf's own sole links are; the chain is therefore
# the one of step5cm.yaml under other root and tip names, and so is the plan. The contact and
# swing soles, the ZMP bounds and the boundary pose are all given in the root and tip frames:
# naming a frame as model.root or model.tip is how a sole is placed. Plan it with
#   safeplan plan models/hoap3/step5cm_frames.yaml -o step.json
# (other names than the shipped kernels' give another model hash: the kernels are compiled just
# in time on first use, docs/JIT.md). The keys are described in runtime/problem/problem_file.hpp.
model:
  urdf: hoap3.urdf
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
