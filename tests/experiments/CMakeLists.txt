# The figure experiments (safeplan experiment zmp-history, zmp-enclosure, stick) end to end on the
# shipped reference step: valid PNG and SVG outputs, data files checked against the ZMP evaluated
# independently (the guaranteed boxes contain every dense sample), bad input and no gnuplot; and
# step-history on the physical step.
find_package(LibXml2 REQUIRED)  # libxml2-dev: a dependency of llvm-14-dev
add_library(experiment_test_support STATIC experiment_test_support.cpp)
target_include_directories(experiment_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(experiment_test_support PUBLIC safemotion_runtime safemotion_shipped
                      LibXml2::LibXml2 GTest::gtest)
target_compile_definitions(experiment_test_support PRIVATE SAFEPLAN_BINARY="$<TARGET_FILE:safeplan>")

add_executable(test_experiments test_figures.cpp)
target_link_libraries(test_experiments PRIVATE experiment_test_support GTest::gtest_main)
target_compile_definitions(test_experiments PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_experiments safeplan)
gtest_discover_tests(test_experiments TEST_PREFIX "experiments." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS experiments)

# step-history on the physical step, planned once (safe, and classical on 10 points) for all its
# tests: one process, so one ctest entry.
add_executable(test_step_history test_step_history.cpp)
target_link_libraries(test_step_history PRIVATE experiment_test_support GTest::gtest_main)
target_compile_definitions(test_step_history PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_step_history safeplan)
add_test(NAME experiments.step_history COMMAND test_step_history)
set_tests_properties(experiments.step_history PROPERTIES LABELS experiments TIMEOUT 300)
