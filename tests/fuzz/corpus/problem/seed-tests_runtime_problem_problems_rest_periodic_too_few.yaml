model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
trajectory:
  degree: 3
  control_points: 4
  cyclic: periodic
boundary:
  rest: true
