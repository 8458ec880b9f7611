model:
  urdf: models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
swing:
  sole: [[-0.04, -0.0415], [0.068, -0.0415], [0.068, 0.0315], [-0.04, 0.0315]]
  clearance: 0.5
  lift: 0.25
