# A turning walk of the HOAP-3 on the 12-joint legs (issue 16): four 5 cm steps, each turning the
# robot to the left by walk.turn (rad). The rows of every step are those of the straight walk
# (walk.yaml, step5cm_3d.yaml): ZMP in the stance sole, half the weight on it, friction mu = 0.5,
# every swing-sole corner above the ground, 1.5 cm lift at mid-step, every joint limit.
# A turn is not the mirror image of a step (the image of a left turn turns right), so the first
# two steps, on the left sole and then the right, are solved as one program: the right foot
# swings from 5 cm behind the left, turned by -turn, to 5 cm in front, turned by +turn; the
# second step starts in the first's end posture and ends in its start posture, so the third and
# fourth steps repeat them (runtime/planner/step_pair.hpp, docs/WALK.md). The joints are at rest
# when the support changes feet. The file is walk.yaml's with walk.turn added.
model:
  urdf: hoap3.urdf
  root: l_sole
  tip: r_sole

walk:
  steps: 4
  turn: 0.1      # 5.7 degrees a step, 23 degrees over the walk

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
