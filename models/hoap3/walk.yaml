# Four 5 cm steps of the HOAP-3 on the 12-joint legs (issue 16): the first on the left sole
# (model.root), the right foot swinging from 5 cm behind to 5 cm in front of it; the second on
# the right sole, the left foot swinging likewise; and so on. Each step has the rows of the
# physical 3-D step (step5cm_3d.yaml): ZMP in the stance sole, half the weight on it, friction
# mu = 0.5, every swing-sole corner above the ground, 1.5 cm lift at mid-step, every joint limit.
# The first step is mirrored (it ends in the mirror image of its start posture) and at rest at
# both ends; the second is its mirror image on the right sole's chain, certified there; the
# third is the first again, one stride on (runtime/planner/walk.hpp). The joints are at rest when
# the support changes feet (docs/WALK.md). The end pose follows from the start under the mirror.
model:
  urdf: hoap3.urdf
  root: l_sole
  tip: r_sole

walk:
  steps: 4

trajectory:
  degree: 3
  control_points: 7
  cyclic: mirror

boundary:
  start: {x: -0.05, y: -0.078, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}
  rest: true

duration: [0.05, 5.0]

# The stance sole of the first step (the left sole, README.md in this folder, "Foot sole"); the
# right sole's outline is the swing sole. The steps on the right sole swap them.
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
