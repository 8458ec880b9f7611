# Sound interval arithmetic and Taylor series (header-only).
add_library(safemotion_interval INTERFACE)
target_include_directories(safemotion_interval INTERFACE ${PROJECT_SOURCE_DIR})

# The kernel sets linked in from generated/ (names from the top-level SAFEMOTION_SHIPPED_KERNELS).
set(includes "")
set(entries "")
foreach(name IN LISTS SAFEMOTION_SHIPPED_KERNELS)
  string(APPEND includes "#include \"${name}.h\"\n")
  string(APPEND entries "SAFEMOTION_SHIPPED(${name}), ")
endforeach()
set(SHIPPED_INCLUDES "${includes}")
set(SHIPPED_ENTRIES "${entries}")
configure_file(shipped_kernels.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/shipped_kernels.cpp @ONLY)

# Trajectories, input enclosures, bounding, files: the planner's runtime.
add_library(safemotion_runtime
  bspline.cpp
  trajectory.cpp
  input_ranges.cpp
  trajectory_file.cpp
  kernel_set.cpp
  piece_enclosure.cpp
  interval_bound.cpp
  constraints.cpp
  model_kernels.cpp
  trajectory_report.cpp
  experiment_table1.cpp
  problem_file.cpp
)
target_include_directories(safemotion_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(safemotion_runtime PUBLIC safemotion_interval safemotion_codegen nlohmann_json::nlohmann_json)
# Problem files (runtime/problem_file.hpp): Debian's libyaml-cpp-dev.
find_package(yaml-cpp REQUIRED)
target_link_libraries(safemotion_runtime PUBLIC yaml-cpp)

add_library(safemotion_shipped ${CMAKE_CURRENT_BINARY_DIR}/shipped_kernels.cpp)
target_link_libraries(safemotion_shipped PUBLIC safemotion_runtime)
foreach(name IN LISTS SAFEMOTION_SHIPPED_KERNELS)
  target_link_libraries(safemotion_shipped PUBLIC ${name}_kernels)
endforeach()

add_subdirectory(planner)

# The subcommands of safeplan, one file each.
add_library(safemotion_commands
  commands/problem_flags.cpp
  commands/plan_command.cpp
  commands/trajectory_commands.cpp
  commands/experiment_command.cpp
)
target_link_libraries(safemotion_commands PUBLIC safemotion_planner)

add_executable(safeplan safeplan_main.cpp)
target_link_libraries(safeplan PRIVATE safemotion_commands)
