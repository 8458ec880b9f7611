# The layers below the planner, one folder each as in runtime/: numeric/ (the floating-point
# environment), trajectory/ (B-splines, exact input ranges and Taylor series, the cyclic map, the
# trajectory file), kernels/ (matching the shipped kernels to a model), problem/ (problem files). The oracle for sampled values is
# MPFR (Debian: libmpfr-dev, with GMP).
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

add_executable(test_runtime
  numeric/test_fp_environment.cpp
  trajectory/test_bspline.cpp
  trajectory/test_input_ranges.cpp
  trajectory/test_trajectory.cpp
  trajectory/test_cyclic_map.cpp
  trajectory/test_trajectory_file.cpp
  kernels/test_model_kernels.cpp
  problem/test_problem_file.cpp
  problem/test_key_override.cpp
)
target_include_directories(test_runtime PRIVATE ${PROJECT_SOURCE_DIR} ${MPFR_INCLUDE_DIR})
target_link_libraries(test_runtime PRIVATE safemotion_shipped ${MPFR_LIBRARY} ${GMP_LIBRARY}
                      GTest::gtest_main)
target_compile_definitions(test_runtime PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_runtime TEST_PREFIX "runtime." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS runtime)
