# A 5 cm walking step of the Fujitsu HOAP-3 that the robot could take: the
# project's main job (README.md, scripts/run-demo). Unlike the paper's set-up
# (step5cm.yaml, kept as it is for the reproduction), every physical condition
# of a step is among the certified rows: the stance foot pushes with at least
# half the robot's weight and does not slip, the ZMP stays in the sole, every
# corner of the swing sole stays above the ground, the swing sole lifts by
# 1.5 cm, and the step starts and ends at rest with the swing sole flat on the
# ground. Plan it with `safeplan plan models/hoap3/step5cm_physical.yaml -o
# step.json`; the keys are described in runtime/problem/problem_file.hpp.

# The paper's 6-dof sagittal chain, from the stance sole to the swing sole.
model:
  urdf: hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal

# Seven control points per joint (four cubic segments): one cubic segment
# cannot start and end at rest and lift the foot in between, and a time
# minimum with it pins every joint at its velocity limit from end to end.
trajectory:
  degree: 3
  control_points: 7
  cyclic: none

# From 5 cm behind the stance foot to 5 cm in front of it, flat on the ground
# (z 0 and pitch 0 hold every swing-sole corner within 1e-5 m above the
# ground at both ends), at rest at both ends: zero joint velocities, so the
# swing sole neither slides at lift-off nor lands with an impact.
boundary:
  start: {x: -0.05, z: 0.0, pitch: 0.0}
  end: {x: 0.05, z: 0.0, pitch: 0.0}
  rest: true

# Bounds on the step duration T, seconds; neither binds at the time minimum.
duration: [0.05, 5.0]

# The stance sole (the l_sole frame, the HOAP-3's left sole outline,
# models/hoap3/README.md): the ZMP stays within its x extent (sagittal
# chain), the ground pushes with at least half the robot's weight, and
# Coulomb friction with mu = 0.5 holds: |f_x| <= 0.5 f_z.
contact:
  friction: 0.5
  normal_min: 50%
  sole: [[-0.04, -0.0315], [0.068, -0.0315], [0.068, 0.0415], [-0.04, 0.0415]]

# The swing sole (the r_sole frame, the right sole outline): every corner at
# z >= 0 over the whole step, and every corner at least 1.5 cm high at the
# middle of the window [0.3, 0.7] of normalised time.
swing:
  sole: [[-0.04, -0.0415], [0.068, -0.0415], [0.068, 0.0315], [-0.04, 0.0315]]
  clearance: 0.0
  lift: 0.015
  lift_window: [0.3, 0.7]

# Joint position, velocity and torque limits come from the URDF, which
# carries the figures of models/hoap3/README.md with their sources and
# assumptions (the 5 rad/s velocity limit is assumed: none is published).

cost: time

# Certified over 5 intervals, each bounded by the order-4 Taylor form over 8
# sub-intervals: the natural form overestimates the friction rows by several
# newtons at this resolution. The classical comparison (`--method classical`)
# uses the paper's 15-point grid.
discretisation:
  method: safe
  grid: 15
  intervals: 5
  splits: 8
  form: taylor
  order: 4

# The safe solve starts where the classical one (15 grid points, from the
# random guess) ends; the stall rule stops at the best feasible point once
# the duration has stopped improving by 1e-5 (relative) over 10 iterations
# within 1e-4 above it or 1e-3 below it (near the optimum the iterates hover
# just under its cost, outside a few rows): the certificate is computed for
# the point returned, like any other.
solver:
  tol: 1.0e-8
  max_iterations: 1000
  margin: 1.0e-6
  start: classical
  stall_change: 1.0e-5
  stall_hover: 1.0e-4
  stall_hover_below: 1.0e-3

seed: 1
