model:
  urdf: models/hoap3/hoap3.urdf
  root: stance_sole
  tip: r_sole
  plane: sagittal
frames:
  stance_sole:
    parent: l_foot
    rpy: [0.0, .nan, 0.0]
