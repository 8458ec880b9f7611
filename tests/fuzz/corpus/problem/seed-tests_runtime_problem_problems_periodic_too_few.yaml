model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
trajectory:
  degree: 2
  control_points: 3
  cyclic: periodic
