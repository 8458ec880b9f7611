model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
zmp:
  x: [-0.04, 0.068]
  form: ratio-free
