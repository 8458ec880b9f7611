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

# The 3-D view (safeplan experiment view) of the 12-joint 3-D step, planned once by the fixture
# experiments.view_plan for both of its tests: the page's scene against the point kernel, walks
# and bad input, and the walk map (test_view); the page in headless Chromium, skipped without one (view_browser).
set(view_dir ${CMAKE_CURRENT_BINARY_DIR}/view)
file(MAKE_DIRECTORY ${view_dir})
add_test(NAME experiments.view_plan
         COMMAND safeplan plan ${PROJECT_SOURCE_DIR}/models/hoap3/step5cm_3d.yaml
                 -o ${view_dir}/step3d.json)
set_tests_properties(experiments.view_plan PROPERTIES FIXTURES_SETUP view_plan
                     LABELS experiments TIMEOUT 300)

add_executable(test_view test_view.cpp test_walk_map.cpp)
target_link_libraries(test_view PRIVATE experiment_test_support GTest::gtest_main)
target_compile_definitions(test_view PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           VIEW_STEP3D="${view_dir}/step3d.json")
add_dependencies(test_view safeplan)
add_test(NAME experiments.view COMMAND test_view)
set_tests_properties(experiments.view PROPERTIES FIXTURES_REQUIRED view_plan
                     LABELS experiments TIMEOUT 300)

find_package(PNG REQUIRED)  # libpng-dev: reads the screenshots back
add_executable(png_compare png_compare.cpp)
target_link_libraries(png_compare PRIVATE PNG::PNG)
find_program(BASH_EXECUTABLE bash REQUIRED)
add_test(NAME experiments.view_browser
         COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.sh
                 $<TARGET_FILE:safeplan> $<TARGET_FILE:png_compare> ${view_dir}/step3d.json
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(experiments.view_browser PROPERTIES FIXTURES_REQUIRED view_plan
                     SKIP_RETURN_CODE 77 LABELS experiments TIMEOUT 300)
