# A periodic 5 cm step of the HOAP-3 on the 12-joint legs (a test of the 3-D mirror, issue 16):
# the end posture is the start's mirror image, positions and velocities, with the roll and yaw
# joints turned the other way (frontend/mirror_signs.hpp). The swing sole's start pose is given as
# equalities; the end pose follows from the mirror condition. No swing-sole rows (walk.yaml has
# them): this is the mirror's test, classical so that it is quick.
model:
  urdf: ../../models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole

trajectory:
  degree: 3
  control_points: 6
  cyclic: periodic

boundary:
  start: {x: -0.05, y: -0.078, z: 0.0, roll: 0.0, pitch: 0.0, yaw: 0.0}

duration: [0.2, 2.0]

contact:
  friction: 0.5
  normal_min: 50%
  sole: [[-0.04, -0.0315], [0.068, -0.0315], [0.068, 0.0415], [-0.04, 0.0415]]

cost: time

discretisation:
  method: classical
  grid: 15

solver:
  tol: 1.0e-8
  max_iterations: 500

seed: 1
