model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
  locks: {l_hip_roll: 0.9}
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
