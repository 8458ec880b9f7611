# The figure experiments (safeplan experiment zmp-history, zmp-enclosure, stick) end to end on the
# shipped reference step: valid PNG and SVG outputs, data files checked against the ZMP evaluated
# independently (the guaranteed boxes contain every dense sample), bad input and no gnuplot.
find_package(LibXml2 REQUIRED)  # libxml2-dev: a dependency of llvm-14-dev
add_executable(test_experiments
  experiment_test_support.cpp
  test_figures.cpp
)
target_include_directories(test_experiments PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_experiments PRIVATE safemotion_runtime safemotion_shipped LibXml2::LibXml2
                      GTest::gtest_main)
target_compile_definitions(test_experiments PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SAFEPLAN_BINARY="$<TARGET_FILE:safeplan>")
add_dependencies(test_experiments safeplan)
gtest_discover_tests(test_experiments TEST_PREFIX "experiments." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS experiments)
