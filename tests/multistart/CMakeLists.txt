# safeplan multistart and sweep: the results CSV and its resume rules, the summary, the worker
# processes (with remote workers beside them), a batch whose runs throw or crash (a stand-in
# planner), the sweep's grid, and the commands end to end on the paper's 5 cm step (a few runs on
# two workers); with MPI, the same under mpirun.
add_executable(test_multistart
  test_results_file.cpp
  test_summary.cpp
  test_worker_pool.cpp
  test_multistart_command.cpp
  test_multistart_runs.cpp
  test_sweep_grid.cpp
  test_sweep_command.cpp
)
target_include_directories(test_multistart PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_multistart PRIVATE safemotion_multistart GTest::gtest_main)
target_compile_definitions(test_multistart PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SAFEPLAN_BINARY="$<TARGET_FILE:safeplan>"
                           SAFEMOTION_HAVE_MPI=$<BOOL:${SAFEMOTION_HAVE_MPI}>)
add_dependencies(test_multistart safeplan)
gtest_discover_tests(test_multistart TEST_PREFIX "multistart." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS multistart)

# Under mpirun on this machine, with --oversubscribe for more ranks than cores.
if(SAFEMOTION_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  add_executable(test_multistart_mpi test_mpi_batches.cpp)
  target_include_directories(test_multistart_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_multistart_mpi PRIVATE safemotion_multistart GTest::gtest_main)
  target_compile_definitions(test_multistart_mpi PRIVATE
                             SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SAFEPLAN_BINARY="$<TARGET_FILE:safeplan>"
                             MPIEXEC_BINARY="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_multistart_mpi safeplan)
  # One mpirun at a time: two jobs of 3 ranks at once on 2 cores, beside each other, once left
  # mpirun waiting for ever on the ranks of a job whose rank 1 the fault test had killed. The
  # timeout turns any such hang into a failure that names the test, not a stalled suite.
  gtest_discover_tests(test_multistart_mpi TEST_PREFIX "multistart." DISCOVERY_MODE PRE_TEST
                       PROPERTIES LABELS mpi RESOURCE_LOCK mpirun TIMEOUT 300)
endif()
