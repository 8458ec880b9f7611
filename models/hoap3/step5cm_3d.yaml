# A 5 cm step of the HOAP-3 on the full 3-D leg chain, with the physical step's rows
# (step5cm_physical.yaml): 12 joints from the stance sole (l_sole) to the swing sole (r_sole),
# hip yaw, roll and pitch, knee, ankle pitch and roll on each leg; the upper body lumped into the
# trunk. The swing sole goes from 5 cm behind to 5 cm in front of the stance sole, 7.8 cm to its
# right (the feet's spacing at the zero posture), flat on the ground and straight at both ends,
# at rest. Certified: the ZMP inside the stance sole polygon (x and y), the ground pushing with
# half the weight, Coulomb friction with mu = 0.5 (as the inner pyramid |f_x|, |f_y| <=
# (mu / sqrt 2) f_z, which lies inside the cone), every swing-sole corner above the ground and
# 1.5 cm up at mid-step, every joint limit. The URDF path is relative to this file.
#
# Not cyclic: one step, rest to rest, its end posture free. walk.yaml in this folder plans the
# mirrored step (it ends in the mirror image of its start, the roll and yaw joints turned the
# other way) and chains it into a walk.
model:
  urdf: hoap3.urdf
  root: l_sole
  tip: r_sole

trajectory:
  degree: 3
  control_points: 7
  cyclic: none

boundary:
  start: {x: -0.05, y: -0.078, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}
  end: {x: 0.05, y: -0.078, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}
  rest: true

duration: [0.05, 5.0]

# The stance sole: the left sole outline (README.md in this folder, "Foot sole"): 41.5 mm to the
# outer (+y) edge, 31.5 mm to the inner one.
contact:
  friction: 0.5
  normal_min: 50%
  sole: [[-0.04, -0.0315], [0.068, -0.0315], [0.068, 0.0415], [-0.04, 0.0415]]

# The swing sole: the right sole outline, in its own frame (the outer edge at -y).
swing:
  sole: [[-0.04, -0.0415], [0.068, -0.0415], [0.068, 0.0315], [-0.04, 0.0315]]
  clearance: 0.0
  lift: 0.015
  lift_window: [0.3, 0.7]

cost: time

# Taylor order 4 on 8 sub-intervals per interval, as for the sagittal physical step.
discretisation:
  method: safe
  grid: 15
  intervals: 5
  splits: 8
  form: taylor
  order: 4

# The safe solve starts where the classical one (15 grid points) ends; the stall rule as for the
# sagittal physical step.
solver:
  tol: 1.0e-8
  max_iterations: 1500
  margin: 1.0e-6
  start: classical
  stall_change: 1.0e-5
  stall_hover: 1.0e-4
  stall_hover_below: 1.0e-3  # as models/hoap3/step5cm_physical.yaml

seed: 1
