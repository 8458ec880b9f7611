model:
  urdf: models/hoap3/hoap3.urdf
  root: stance_sole
  tip: r_sole
  plane: sagittal
frames:
  stance_sole:
    xyz: [0.0, 0.0, -0.04]
