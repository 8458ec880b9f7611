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

find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
get_directory_property(hoap3_from_r_sole DIRECTORY ${PROJECT_SOURCE_DIR}/tests/tools
                       DEFINITION hoap3_rerooted_r)

# plan_oracle_test(NAME PROBLEM DEFINE [SOURCE]): `safeplan plan PROBLEM` writes NAME.json (the
# fixture NAME.plan), and test_NAME.cpp (or SOURCE) checks it with KDL (on the HOAP-3 re-rooted
# at either sole), MPFR and urdfdom alone, the file's path in its macro DEFINE.
function(plan_oracle_test name problem define)
  set(source test_${name}.cpp)
  if(ARGC GREATER 3)
    set(source ${ARGV3})
  endif()
  # A walk's turn per step as its problem file states it (walk.turn, 0 without), for the oracle
  # to expect independently of what the planner wrote.
  file(STRINGS ${problem} turn_line REGEX "^  turn: ")
  set(turn 0.0)
  if(turn_line)
    string(REGEX REPLACE "^  turn: *([-+0-9.eE]+).*" "\\1" turn "${turn_line}")
  endif()
  add_test(NAME ${name}.plan
           COMMAND safeplan plan ${problem} -o ${CMAKE_CURRENT_BINARY_DIR}/${name}.json)
  set_tests_properties(${name}.plan PROPERTIES FIXTURES_SETUP ${name} TIMEOUT 600)
  add_executable(test_${name} ${source})
  add_dependencies(test_${name} rerooted_models)
  target_link_libraries(test_${name} PRIVATE safemotion_kdl_oracle safemotion_interval
                                             nlohmann_json::nlohmann_json GTest::gtest_main
                                             ${MPFR_LIBRARY} ${GMP_LIBRARY})
  target_compile_definitions(test_${name} PRIVATE
    SAFEMOTION_HOAP3_FROM_L_SOLE="${hoap3_from_l_sole}"
    SAFEMOTION_HOAP3_FROM_R_SOLE="${hoap3_from_r_sole}"
    ${define}="${CMAKE_CURRENT_BINARY_DIR}/${name}.json" SAFEMOTION_EXPECTED_TURN=${turn})
  gtest_discover_tests(test_${name} TEST_PREFIX "${name}." DISCOVERY_MODE PRE_TEST
                       PROPERTIES FIXTURES_REQUIRED ${name})
endfunction()

# The main job's physical step.
plan_oracle_test(physical_step ${PROJECT_SOURCE_DIR}/models/hoap3/step5cm_physical.yaml
                 SAFEMOTION_PHYSICAL_STEP)
# The 3-D mirror: a periodic step on the 12-joint legs, its end pose and the foot's rate of
# change there against the mirror image of the start.
plan_oracle_test(periodic_mirror ${PROJECT_SOURCE_DIR}/tests/data/step3d_periodic.yaml
                 SAFEMOTION_PERIODIC_STEP)
# The shipped walk: every step and every exchange of feet. Release only: its two 12-joint safe
# solves take over 10 minutes under AddressSanitizer on 2 cores (the walk's readers and error
# cases run in both builds).
if(NOT SAFEMOTION_SANITIZE)
  plan_oracle_test(walk_oracle ${PROJECT_SOURCE_DIR}/models/hoap3/walk.yaml SAFEMOTION_WALK)
  # The turning walk: the same checks, and each stance sole turned by walk.turn.
  plan_oracle_test(walk_turn_oracle ${PROJECT_SOURCE_DIR}/models/hoap3/walk_turn.yaml
                   SAFEMOTION_WALK test_walk_oracle.cpp)
endif()
