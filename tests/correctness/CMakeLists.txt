# Correctness against independent oracles. KDL (orocos-kdl) is the oracle for Newton-Euler
# torques and the ground reaction wrench; it is used here only, never by safemotion itself.
find_package(orocos_kdl REQUIRED)

# Our own urdfdom -> KDL conversion (Debian's kdl_parser drags in ROS 1).
add_library(safemotion_kdl_oracle STATIC kdl_from_urdf.cpp)
target_include_directories(safemotion_kdl_oracle PUBLIC ${PROJECT_SOURCE_DIR}
                                                        ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(safemotion_kdl_oracle PUBLIC ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model)
target_compile_definitions(safemotion_kdl_oracle PRIVATE
                           SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(test_name kdl_oracle base_wrench)
  add_executable(test_${test_name} test_${test_name}.cpp)
  target_link_libraries(test_${test_name} PRIVATE safemotion_kdl_oracle safemotion_frontend
                                                  GTest::gtest_main)
  gtest_discover_tests(test_${test_name} TEST_PREFIX "${test_name}." DISCOVERY_MODE PRE_TEST)
endforeach()

# Impossible inertias lumped, refused or accepted (frontend/inertia_check.hpp); the chain body
# lumped by hand (tests/data/gripper_arm_lumped.urdf) is the oracle.
add_executable(test_inertia_policy test_inertia_policy.cpp)
target_link_libraries(test_inertia_policy PRIVATE safemotion_frontend GTest::gtest_main)
target_compile_definitions(test_inertia_policy PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_inertia_policy TEST_PREFIX "inertia." DISCOVERY_MODE PRE_TEST)

# The compiled kernels (tests/kernel_registry.hpp) against the interpreter, newton_euler<double>,
# KDL and finite differences. KDL needs chains that go down the URDF tree, so the HOAP-3 chains
# l_sole -> r_sole use the copy re-rooted at l_sole that tests/tools writes (same path as there).
get_directory_property(hoap3_from_l_sole DIRECTORY ${PROJECT_SOURCE_DIR}/tests/tools
                       DEFINITION hoap3_rerooted)
if(NOT hoap3_from_l_sole)
  message(FATAL_ERROR "tests/tools must be added before tests/correctness (it defines hoap3_rerooted)")
endif()
add_executable(test_kernels test_kernels.cpp)
add_dependencies(test_kernels rerooted_models)
target_link_libraries(test_kernels PRIVATE safemotion_test_kernels safemotion_kdl_oracle
                                           GTest::gtest_main)
target_compile_definitions(test_kernels PRIVATE
                           SAFEMOTION_HOAP3_FROM_L_SOLE="${hoap3_from_l_sole}")
gtest_discover_tests(test_kernels TEST_PREFIX "kernels." DISCOVERY_MODE PRE_TEST)

# The main job's physical step, planned by safeplan, checked by KDL, MPFR and urdfdom alone.
add_test(NAME physical_step.plan
         COMMAND safeplan plan ${PROJECT_SOURCE_DIR}/models/hoap3/step5cm_physical.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/physical_step.json)
set_tests_properties(physical_step.plan PROPERTIES FIXTURES_SETUP physical_step)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
add_executable(test_physical_step test_physical_step.cpp)
add_dependencies(test_physical_step rerooted_models)
target_link_libraries(test_physical_step PRIVATE safemotion_kdl_oracle safemotion_interval
                                                 nlohmann_json::nlohmann_json GTest::gtest_main
                                                 ${MPFR_LIBRARY} ${GMP_LIBRARY})
target_compile_definitions(test_physical_step PRIVATE
  SAFEMOTION_HOAP3_FROM_L_SOLE="${hoap3_from_l_sole}"
  SAFEMOTION_PHYSICAL_STEP="${CMAKE_CURRENT_BINARY_DIR}/physical_step.json")
gtest_discover_tests(test_physical_step TEST_PREFIX "physical_step." DISCOVERY_MODE PRE_TEST
                     PROPERTIES FIXTURES_REQUIRED physical_step)

# The 3-D mirror: a periodic step on the 12-joint legs, planned by safeplan, its end pose and the
# foot's rate of change there checked against the mirror image of the start by KDL and MPFR.
add_test(NAME periodic_mirror.plan
         COMMAND safeplan plan ${PROJECT_SOURCE_DIR}/tests/data/step3d_periodic.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/periodic_mirror.json)
set_tests_properties(periodic_mirror.plan PROPERTIES FIXTURES_SETUP periodic_mirror)
add_executable(test_periodic_mirror test_periodic_mirror.cpp)
add_dependencies(test_periodic_mirror rerooted_models)
target_link_libraries(test_periodic_mirror PRIVATE safemotion_kdl_oracle safemotion_interval
                                                   nlohmann_json::nlohmann_json GTest::gtest_main
                                                   ${MPFR_LIBRARY} ${GMP_LIBRARY})
target_compile_definitions(test_periodic_mirror PRIVATE
  SAFEMOTION_HOAP3_FROM_L_SOLE="${hoap3_from_l_sole}"
  SAFEMOTION_PERIODIC_STEP="${CMAKE_CURRENT_BINARY_DIR}/periodic_mirror.json")
gtest_discover_tests(test_periodic_mirror TEST_PREFIX "periodic_mirror." DISCOVERY_MODE PRE_TEST
                     PROPERTIES FIXTURES_REQUIRED periodic_mirror)

# The shipped walk: planned by safeplan, every step and every exchange of feet checked by KDL
# (on the URDF re-rooted at each stance sole), MPFR and urdfdom alone.
get_directory_property(hoap3_from_r_sole DIRECTORY ${PROJECT_SOURCE_DIR}/tests/tools
                       DEFINITION hoap3_rerooted_r)
add_test(NAME walk_oracle.plan
         COMMAND safeplan plan ${PROJECT_SOURCE_DIR}/models/hoap3/walk.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/walk.json)
set_tests_properties(walk_oracle.plan PROPERTIES FIXTURES_SETUP walk_oracle TIMEOUT 600)
add_executable(test_walk_oracle test_walk_oracle.cpp)
add_dependencies(test_walk_oracle rerooted_models)
target_link_libraries(test_walk_oracle PRIVATE safemotion_kdl_oracle safemotion_interval
                                               nlohmann_json::nlohmann_json GTest::gtest_main
                                               ${MPFR_LIBRARY} ${GMP_LIBRARY})
target_compile_definitions(test_walk_oracle PRIVATE
  SAFEMOTION_HOAP3_FROM_L_SOLE="${hoap3_from_l_sole}"
  SAFEMOTION_HOAP3_FROM_R_SOLE="${hoap3_from_r_sole}"
  SAFEMOTION_WALK="${CMAKE_CURRENT_BINARY_DIR}/walk.json")
gtest_discover_tests(test_walk_oracle TEST_PREFIX "walk_oracle." DISCOVERY_MODE PRE_TEST
                     PROPERTIES FIXTURES_REQUIRED walk_oracle)
