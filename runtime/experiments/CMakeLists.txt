# The paper's figures reproduced (`safeplan experiment zmp-history|zmp-enclosure|stick`) and the
# physical step's (`step-history`): data files, gnuplot scripts and their PNG/SVG, and an
# animated SVG of the motions.
add_library(safemotion_experiments
  experiment_files.cpp
  table1.cpp
  zmp_history.cpp
  step_history.cpp
  step_history_plot.cpp
  zmp_enclosure.cpp
  stick_kinematics.cpp
  stick_figure.cpp
  stick_animation.cpp
)
target_link_libraries(safemotion_experiments PUBLIC safemotion_planner)
