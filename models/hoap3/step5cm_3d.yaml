# A 5 cm step of the HOAP-3 on the full 3-D leg chain: 12 joints from the stance sole (l_sole)
# to the swing sole (r_sole), hip yaw, roll and pitch, knee, ankle pitch and roll on each leg;
# the upper body lumped into the trunk. The swing sole goes from 5 cm behind to 5 cm in front of
# the stance sole, 7.8 cm to its right (the feet's spacing at the zero posture), flat and
# straight; the ZMP must stay inside the stance sole along x (as for the sagittal problems) and
# across it along y: 41.5 mm to the outer (left, +y) edge and 31.5 mm to the inner one
# (README.md in this folder, "Foot sole"). The URDF path is relative to this file.
#
# Not cyclic: mirroring the 3-D posture onto the other leg would flip the signs of the roll and
# yaw joints, which the planner's mirror map does not do yet; every control point is free.
model:
  urdf: hoap3.urdf
  root: l_sole
  tip: r_sole

trajectory:
  degree: 3
  control_points: 4
  cyclic: none

boundary:
  start: {x: -0.05, y: -0.078, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}
  end: {x: 0.05, y: -0.078, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}

duration: [0.01, 3.0]

zmp:
  x: [-0.04, 0.068]
  y: [-0.0315, 0.0415]

cost: time

# Taylor order 4 on 4 sub-intervals per interval: the form that reaches the paper's accuracy
# with the fewest evaluations (docs/TABLE1.md); the natural inclusion at N_b = 128 costs 12x
# more on this 12-joint chain.
discretisation:
  method: safe
  grid: 15
  intervals: 5
  splits: 4
  form: taylor
  order: 4

# 49 free parameters: Ipopt needs about 700 iterations here (about 10 s of CPU), the sagittal
# problem's 19 about 100.
solver:
  tol: 1.0e-8
  max_iterations: 1500
  margin: 1.0e-6

seed: 1
