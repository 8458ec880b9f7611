# One 5 cm walking step of the Fujitsu HOAP-3 in the sagittal plane: the
# set-up of Lengagne, Ramdani and Fraisse, "A new method for generating safe
# motions for humanoid robots" (the reference paper, see README.md),
# section V-A, which gives tables II to VI.
# Plan it with `safeplan plan models/hoap3/step5cm.yaml -o step.json`; flags
# such as --method, --cost, --grid, --intervals and --splits override the
# values below. The keys are described in runtime/problem/problem_file.hpp.

# The paper's 6-dof serial chain (section II-A): from the stance foot, fixed
# to the ground, to the swing foot, pitch joints only (stance ankle, knee and
# hip, then swing hip, knee and ankle); the upper body is lumped into the
# trunk at the hips. The URDF path is relative to this file.
model:
  urdf: hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal

# Joint trajectories on clamped uniform cubic B-splines with 4 control points
# (one cubic segment). The step is cyclic: the final posture is the initial
# one with the legs swapped, which fixes every joint's last control point, so
# the planner has (4 - 1) x 6 + 1 = 19 parameters (section V-A).
trajectory:
  degree: 3
  control_points: 4
  cyclic: mirror

# The swing-foot pose in the stance-sole frame at the start and the end of the
# step (section III-C: the position of the flying foot at the beginning and at
# the end of the motion): 5 cm behind the stance foot, then 5 cm in front
# of it, flat on the ground. Metres and radians.
boundary:
  start: {x: -0.05, z: 0.0, pitch: 0.0}
  end: {x: 0.05, z: 0.0, pitch: 0.0}

# Bounds on the step duration T, seconds. They only keep T positive and
# finite: neither binds at the time-minimum, which the limits below set.
# The paper's time-minimal 5 cm steps take 1.055 to 1.905 s (tables II and
# III); on this model, with the assumed 5 rad/s, the shortest certified 5 cm
# step takes 0.048 s (the velocities bind, at the step's ends). The paper's
# velocity limits are not published, so its figure cannot be reproduced, and
# the model is not tuned to match it (docs/RESULTS.md).
duration: [0.01, 3.0]

# Joint position, velocity and torque limits (section III-D, eq. 12) come from
# the URDF, which carries the figures of models/hoap3/README.md (their
# sources and assumptions): the manual's position limits, the PEAK
# torques (hip pitch 3 N m; knee and ankle pitch 4.5 N m) and an assumed
# 5 rad/s for every joint (velocity limits are not published). Which torques
# the paper used, rated or peak, is not stated. To plan with the rated torques
# instead, add a `limits` block with one entry per pitch joint giving its
# `effort`: 1.5 for l_hip_pitch and r_hip_pitch, 2 for l_knee, r_knee,
# l_ankle_pitch and r_ankle_pitch.

# The ZMP must stay inside the stance sole along the walking direction: from
# 0.04 m behind to 0.068 m in front of the ankle, the foot's size (sections
# III-F and IV-D). The sagittal chain has no y bound.
zmp:
  x: [-0.04, 0.068]

# Minimise the step duration (tables II and III); `energy` gives tables IV
# and V. On this model, with the duration bounds above, the energy-minimum
# is a near-passive swing of about 0.05 to 0.1 s with E ~ 1e-5 (N m)^2 s,
# reached from many nearby local minima; with `--duration 1,3` it is
# the shortest step allowed, T = 1 s (for 5 cm, E = 0.1148; docs/RESULTS.md).
cost: time

# The safe discretisation: [0, 1] in 5 intervals, each bounded by interval
# evaluation over 128 sub-intervals (section V-A; the choice of 128 is
# section IV-C, table I). The classical comparison (`--method classical`)
# uses a grid of 15 points (section V-A).
discretisation:
  method: safe
  grid: 15
  intervals: 5
  splits: 128
  form: natural

# Ipopt, as in the paper (section V-A), which does not give its settings:
# these are this project's. The margin tightens every limit slightly while
# planning so that the certificate holds with no tolerance at all. When
# Ipopt gives up (iteration limit, local infeasibility), it starts once more
# from the best feasible point it met: on the safe rows, which are not
# differentiable, its filter and Hessian model can stall where a fresh start
# still makes progress (it rescued all 7 failures of 500 safe runs).
solver:
  tol: 1.0e-8
  max_iterations: 500
  restarts: 1
  margin: 1.0e-6

# The random initial guess; the paper repeats each optimisation from 500
# random initial conditions (section V-A; `safeplan multistart --runs 500`).
seed: 1
