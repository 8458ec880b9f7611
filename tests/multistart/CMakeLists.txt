# safeplan multistart: the results CSV and its resume rules, the summary, the worker processes,
# a batch whose runs throw or crash (a stand-in planner), and the command end to end on the
# paper's 5 cm step (a few runs on two workers).
add_executable(test_multistart
  test_results_file.cpp
  test_summary.cpp
  test_worker_pool.cpp
  test_multistart_command.cpp
  test_multistart_runs.cpp
)
target_include_directories(test_multistart PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_multistart PRIVATE safemotion_multistart GTest::gtest_main)
target_compile_definitions(test_multistart PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SAFEPLAN_BINARY="$<TARGET_FILE:safeplan>")
add_dependencies(test_multistart safeplan)
gtest_discover_tests(test_multistart TEST_PREFIX "multistart." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS multistart)
