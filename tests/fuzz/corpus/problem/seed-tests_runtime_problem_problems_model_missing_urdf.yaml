model:
  root: l_sole
  tip: r_sole
