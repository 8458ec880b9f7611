# Bring your own robot (docs/AOT.md, docs/JIT.md). Ahead of time: a planner built in this tree by
# safemotion_add_planner for the 3-D test arm, and one built by a separate project against an
# installed copy of this build (for the two-link pendulum, so that the test stays quick). Just
# in time: safeplan compiling kernels itself, against the linked ones, with its cache, and with
# the system compiler. Every test has its own kernel cache in the build tree, never the user's.
safemotion_add_planner(arm3d_planner URDF ${PROJECT_SOURCE_DIR}/models/test/arm3d.urdf
  ROOT base_link TIP tool)

set(shipped ${PROJECT_SOURCE_DIR}/models/hoap3/reference_step.json)
set(caches ${CMAKE_CURRENT_BINARY_DIR}/kernel-cache)
add_test(NAME aot.arm3d_planner
  COMMAND ${CMAKE_COMMAND} -DPLANNER=$<TARGET_FILE:arm3d_planner> -DSAFEPLAN=$<TARGET_FILE:safeplan>
          -DTRAJECTORY=${CMAKE_CURRENT_SOURCE_DIR}/arm3d_trajectory.json -DJOINTS=5
          -DSHIPPED=${shipped} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_planner.cmake)

# The outside project needs the whole package installed first (every installed target built).
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME aot.install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_fresh.cmake)
set_tests_properties(aot.install PROPERTIES FIXTURES_SETUP safemotion_installed)
add_test(NAME aot.outside_project
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/outside
          -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/outside -DGENERATOR=${CMAKE_GENERATOR}
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
          -DROBOT_URDF=${PROJECT_SOURCE_DIR}/models/test/pendulum2.urdf
          -DTRAJECTORY=${CMAKE_CURRENT_SOURCE_DIR}/pendulum2_trajectory.json -DJOINTS=2
          -DSHIPPED=${shipped} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_outside.cmake)
set_tests_properties(aot.outside_project PROPERTIES FIXTURES_REQUIRED safemotion_installed
                     TIMEOUT 300)

set(jit_check ${CMAKE_COMMAND} -DSAFEPLAN=$<TARGET_FILE:safeplan>)
add_test(NAME jit.plan_matches_aot
  COMMAND ${jit_check} -DMODE=plan -DKERNEL_CACHE=${caches}/plan
          -DPROBLEM=${PROJECT_SOURCE_DIR}/models/hoap3/step5cm.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_jit.cmake)
add_test(NAME jit.cache
  COMMAND ${jit_check} -DMODE=cache -DKERNEL_CACHE=${caches}/cache
          -DTRAJECTORY=${CMAKE_CURRENT_SOURCE_DIR}/pendulum2_trajectory.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_jit.cmake)
add_executable(test_jit_kernels test_jit_kernels.cpp)
target_link_libraries(test_jit_kernels PRIVATE safemotion_jit safemotion_shipped GTest::gtest_main)
target_compile_definitions(test_jit_kernels PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_jit_kernels TEST_PREFIX "jit." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS jit)
add_test(NAME jit.parts_a_command_needs
  COMMAND ${jit_check} -DMODE=parts -DKERNEL_CACHE=${caches}/parts
          -DPROBLEM=${PROJECT_SOURCE_DIR}/models/test/arm3d_reach.yaml
          -DTAYLOR_PROBLEM=${PROJECT_SOURCE_DIR}/models/hoap3/step5cm_physical.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_jit.cmake)
find_program(BASH_EXECUTABLE bash REQUIRED)
add_test(NAME jit.concurrent_first_plans
  COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/concurrent_jit_test.sh
          $<TARGET_FILE:safeplan> ${PROJECT_SOURCE_DIR}/models/test/arm3d_reach.yaml)
set(jit_tests jit.plan_matches_aot jit.cache jit.parts_a_command_needs jit.concurrent_first_plans)
if(SAFEMOTION_JIT_BACKEND STREQUAL "clang")
  add_test(NAME jit.system_compiler
    COMMAND ${jit_check} -DMODE=system -DKERNEL_CACHE=${caches}/system
            -DTRAJECTORY=${CMAKE_CURRENT_SOURCE_DIR}/pendulum2_trajectory.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_jit.cmake)
  list(APPEND jit_tests jit.system_compiler)
endif()
set_tests_properties(${jit_tests} PROPERTIES LABELS jit TIMEOUT 120)
set_tests_properties(aot.arm3d_planner aot.install aot.outside_project PROPERTIES LABELS aot)
