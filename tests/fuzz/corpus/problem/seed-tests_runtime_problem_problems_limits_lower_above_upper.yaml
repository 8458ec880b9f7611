model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
limits:
  l_knee: {lower: 1.0, upper: 0.5}
