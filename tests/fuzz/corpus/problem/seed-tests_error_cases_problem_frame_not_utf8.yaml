model:
  urdf: models/hoap3/hoap3.urdf
  root: stance_ÿsole
  tip: r_sole
  plane: sagittal
frames:
  stance_ÿsole: {parent: l_foot, xyz: [0.0, 0.0, -0.04]}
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
