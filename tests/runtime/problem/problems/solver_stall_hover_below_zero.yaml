model:
  urdf: ../../../../models/hoap3/hoap3.urdf
  root: l_sole
  tip: r_sole
  plane: sagittal
solver:
  stall_hover_below: 0
