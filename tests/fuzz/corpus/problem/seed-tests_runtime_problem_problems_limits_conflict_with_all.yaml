model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
limits:
  all: {lower: 0.0}
  l_knee: {upper: -0.5}
