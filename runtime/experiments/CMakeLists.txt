# The paper's figures reproduced (`safeplan experiment zmp-history|zmp-enclosure|stick`) and the
# physical step's (`step-history`): data files, gnuplot scripts and their PNG/SVG, and an
# animated SVG of the motions; the motion in 3-D in the browser (`view`); a walk from above with
# its margins per step (`walk-map`).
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
  view_input.cpp
  view_scene.cpp
  view.cpp
  walk_map.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/view_page_text.cpp
)
target_link_libraries(safemotion_experiments PUBLIC safemotion_planner)

# The view's page compiled in, again whenever view_page.html changes.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/view_page_text.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/view_page.html
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/view_page_text.cpp
          -DHEADER=runtime/experiments/view_page.hpp -DNAMESPACE=safemotion::experiments
          -DFUNCTION=view_page_template -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view_page.html ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding runtime/experiments/view_page.html"
  VERBATIM)
