# Sound interval arithmetic and Taylor series (header-only).
add_library(safemotion_interval INTERFACE)
target_include_directories(safemotion_interval INTERFACE ${PROJECT_SOURCE_DIR})

# The kernel sets shipped in generated/ (names from the top-level SAFEMOTION_SHIPPED_KERNELS).
include(${PROJECT_SOURCE_DIR}/cmake/SafemotionKernels.cmake)
safemotion_kernel_registry(${CMAKE_CURRENT_BINARY_DIR}/shipped_kernels.cpp
  KERNELS ${SAFEMOTION_SHIPPED_KERNELS})

# The layers below the planner, one library: trajectories and their files (trajectory/), the
# kernel sets and their loading (kernels/), bounding and constraints (bound/), problem files
# (problem/). runtime/README.md says what each folder owns and may include.
add_library(safemotion_runtime
  numeric/fp_environment.cpp
  trajectory/bspline.cpp
  trajectory/trajectory.cpp
  trajectory/input_ranges.cpp
  trajectory/atomic_write.cpp
  trajectory/trajectory_file.cpp
  kernels/kernel_set.cpp
  kernels/model_kernels.cpp
  bound/piece_enclosure.cpp
  bound/interval_bound.cpp
  bound/constraints.cpp
  bound/trajectory_report.cpp
  problem/problem_file.cpp
  problem/key_override.cpp
  problem/yaml_documents.cpp
)
target_include_directories(safemotion_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(safemotion_runtime PUBLIC safemotion_interval safemotion_codegen nlohmann_json::nlohmann_json)
# Problem files (runtime/problem/problem_file.hpp): Debian's libyaml-cpp-dev.
find_package(yaml-cpp REQUIRED)
target_link_libraries(safemotion_runtime PUBLIC yaml-cpp)

# The registry of the shipped kernel sets: linked by each program that wants them (safeplan, the
# tests), not by the libraries, so an ahead-of-time planner can link its own registry instead.
add_library(safemotion_shipped ${CMAKE_CURRENT_BINARY_DIR}/shipped_kernels.cpp)
target_link_libraries(safemotion_shipped PUBLIC safemotion_runtime)
foreach(name IN LISTS SAFEMOTION_SHIPPED_KERNELS)
  target_link_libraries(safemotion_shipped PUBLIC ${name}_kernels)
endforeach()

add_subdirectory(planner)
add_subdirectory(experiments)
add_subdirectory(multistart)

# The subcommands of safeplan, one file each.
add_library(safemotion_commands
  cli/problem_flags.cpp
  cli/batch_flags.cpp
  cli/plan_command.cpp
  cli/trajectory_commands.cpp
  cli/experiment_command.cpp
  cli/multistart_command.cpp
  cli/sweep_command.cpp
  cli/figure_commands.cpp
)
target_link_libraries(safemotion_commands PUBLIC safemotion_planner safemotion_multistart
                      safemotion_experiments)

# safeplan's main() as a library, so every planner executable (safeplan, and each one
# safemotion_add_planner builds) shares it and differs only in the kernel registry it links.
add_library(safemotion_safeplan_main STATIC cli/safeplan_main.cpp)
target_link_libraries(safemotion_safeplan_main PUBLIC safemotion_commands)

add_executable(safeplan ${CMAKE_CURRENT_BINARY_DIR}/shipped_kernels.cpp)
target_link_libraries(safeplan PRIVATE safemotion_safeplan_main)
foreach(name IN LISTS SAFEMOTION_SHIPPED_KERNELS)
  target_link_libraries(safeplan PRIVATE ${name}_kernels)
endforeach()

# Just-in-time kernels for models with none linked in (runtime/kernels/jit/, docs/JIT.md).
add_subdirectory(kernels/jit)
target_link_libraries(safemotion_safeplan_main PUBLIC safemotion_jit)
