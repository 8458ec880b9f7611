# The planner: NLP gradients against finite differences, equality rank, end-to-end solves of the
# paper's 5 cm step (both methods, both costs), certification and verification, failures.
add_executable(test_planner
  test_dense_bfgs.cpp
  test_nlp.cpp
  test_plan.cpp
  test_constraint_set.cpp
  test_fail_closed.cpp
  test_continuity.cpp
  test_image_headroom.cpp
  test_joined_nlp.cpp
  test_walk_turn.cpp
  test_stall_rule.cpp
  test_kkt_factor.cpp
  test_evaluation_threads.cpp
  test_stuck_rule.cpp
)
# LAPACK's dsyev is test_kkt_factor's oracle for the inertia (the factorisation itself uses none).
find_package(LAPACK REQUIRED)
target_include_directories(test_planner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_planner PRIVATE safemotion_planner safemotion_shipped GTest::gtest_main
                                           LAPACK::LAPACK)
target_compile_definitions(test_planner PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_planner TEST_PREFIX "planner." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS planner)

# A test of safeplan through its command line (safeplan_runner.hpp): one process for all of its
# cases, so they can share the plans they make once.
function(safeplan_cli_test name)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SAFEPLAN_EXECUTABLE="$<TARGET_FILE:safeplan>")
  add_dependencies(test_${name} safeplan)
  add_test(NAME planner.${name} COMMAND test_${name})
  set_tests_properties(planner.${name} PROPERTIES LABELS planner TIMEOUT 300)
endfunction()

# safeplan on files that would certify what the robot cannot do: relaxed limits, dropped rows,
# tampered certificates, a changed model, degree 1, zero URDF limits (one plan of the 5 cm step).
safeplan_cli_test(verify_integrity)

# The physical step's instant rows (lift, flat ends): planned, verified, refused when tampered.
safeplan_cli_test(physical_certificate)

# The planner's figures (median solve time, iterations, evaluations over seeds); not a test.
add_executable(planner_figures planner_figures.cpp)
target_include_directories(planner_figures PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(planner_figures PRIVATE safemotion_planner safemotion_shipped)
target_compile_definitions(planner_figures PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# safeplan plan on bad input and on a solver failure: exit codes, messages, no file written over.
find_program(BASH_EXECUTABLE bash REQUIRED)
add_test(NAME planner.plan_cli COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli_test.sh
                                       $<TARGET_FILE:safeplan> ${PROJECT_SOURCE_DIR})
set_tests_properties(planner.plan_cli PROPERTIES LABELS planner TIMEOUT 120)

# Impossible inertias through safegen and safeplan: refused on the chain, accepted with the flag or
# the problem-file key, recorded in the trajectory, and verify rebuilding the same model.
add_test(NAME planner.accept_inertia
         COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/accept_inertia_test.sh
                 $<TARGET_FILE:safegen> $<TARGET_FILE:safeplan> ${PROJECT_SOURCE_DIR})
set_tests_properties(planner.accept_inertia PROPERTIES LABELS planner TIMEOUT 300)

# The example problems beyond the sagittal chain: the 3-D arm (with its ahead-of-time planner from
# tests/aot), the UR5 of docs/BRING_YOUR_OWN_ROBOT.md (just in time) and the HOAP-3 3-D leg chain.
add_test(NAME planner.plan_models
         COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plan_models_test.sh
                 $<TARGET_FILE:safeplan> $<TARGET_FILE:arm3d_planner> ${PROJECT_SOURCE_DIR})
set_tests_properties(planner.plan_models PROPERTIES LABELS planner TIMEOUT 300)

# The 5 cm step with cyclic periodic and with boundary.rest, planned, certified and verified
# through the command line; verify refusing a file whose stated end conditions do not hold.
safeplan_cli_test(continuity_cli)

# A turning walk whose pair is not solved: tried again from the pair of half the turn.
safeplan_cli_test(walk_turn_cli)
