# Performance: the generated kernels against KDL's recursive Newton-Euler in one process, with
# Google Benchmark. Not a timed test: ctest only checks that the binary runs (performance.smoke);
# the figures come from a Release build, as docs/PERFORMANCE.md describes.
find_package(benchmark REQUIRED)

# KDL's chain goes from l_sole down to r_sole, so it is built from the HOAP-3 URDF re-rooted at
# l_sole, which tests/tools writes at build time (the same file test_reroot reads).
get_directory_property(hoap3_rerooted DIRECTORY ${PROJECT_SOURCE_DIR}/tests/tools
                       DEFINITION hoap3_rerooted)
if(NOT hoap3_rerooted)
  message(FATAL_ERROR "tests/tools must be added before tests/performance (hoap3_rerooted)")
endif()

add_executable(bench_kernels bench_kernels.cpp)
add_dependencies(bench_kernels rerooted_models)
target_link_libraries(bench_kernels PRIVATE
  hoap3_sagittal_kernels hoap3_legs_kernels safemotion_codegen safemotion_kdl_oracle
  benchmark::benchmark)
target_compile_definitions(bench_kernels PRIVATE
  SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFEMOTION_HOAP3_REROOTED="${hoap3_rerooted}")

# A smoke test, not a timed one: the binary checks its kernels against KDL on every state (both
# chains) and then runs the sagittal benchmarks briefly. Benchmark 1.7.1 (Debian 12) takes
# --benchmark_min_time as plain seconds; the "0.01s" form is 1.8 and later.
add_test(NAME performance.smoke
         COMMAND bench_kernels --benchmark_min_time=0.01 --benchmark_filter=/hoap3_sagittal$)
set_tests_properties(performance.smoke PROPERTIES LABELS performance TIMEOUT 120)

# Table I (docs/TABLE1.md): every constraint function of the reference step over K = 5
# intervals, the natural inclusion at N_b = 128 (the paper's choice) against each form at the
# smallest N_b reaching eps <= 0.34 %, and the ZMP alone. The smoke test uses a coarse reference
# (--quick) and runs each benchmark briefly.
add_executable(bench_bounds bench_bounds.cpp)
target_link_libraries(bench_bounds PRIVATE safemotion_shipped safemotion_experiments benchmark::benchmark)
target_compile_definitions(bench_bounds PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME performance.bounds_smoke COMMAND bench_bounds --quick --benchmark_min_time=0.01)
set_tests_properties(performance.bounds_smoke PROPERTIES LABELS performance TIMEOUT 300)

# The generic-library baseline of the interval kernel: the templated Newton-Euler evaluated with
# Boost.Interval (two rounding policies) against the generated kernel, on the same boxes: time
# and enclosure width (bench_boost_interval.cpp; docs/PERFORMANCE.md). -frounding-math for the
# Boost policy that switches the rounding mode; the generated kernel is compiled elsewhere.
add_executable(bench_boost_interval bench_boost_interval.cpp)
target_link_libraries(bench_boost_interval PRIVATE safemotion_shipped benchmark::benchmark)
target_compile_definitions(bench_boost_interval PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(bench_boost_interval PRIVATE -frounding-math)
add_test(NAME performance.boost_interval_smoke
         COMMAND bench_boost_interval --benchmark_min_time=0.01)
set_tests_properties(performance.boost_interval_smoke PROPERTIES LABELS performance TIMEOUT 120)

# Rank 0's work per row of a batch (docs/MPI.md): parse the row, append it, progress.
add_executable(bench_results_rows bench_results_rows.cpp)
target_link_libraries(bench_results_rows PRIVATE safemotion_multistart benchmark::benchmark)
add_test(NAME performance.results_rows_smoke COMMAND bench_results_rows --benchmark_min_time=0.01)
set_tests_properties(performance.results_rows_smoke PROPERTIES LABELS performance TIMEOUT 120)
