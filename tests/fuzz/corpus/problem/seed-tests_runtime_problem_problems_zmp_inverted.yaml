model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
zmp:
  x: [0.068, -0.04]
