model:
  urdf: tests/runtime/problem/problems/no_such_robot.urdf
  root: l_sole
  tip: r_sole
