# The include layering of runtime/ and the folders below it (runtime/README.md): the real tree
# keeps it, and the check fails on seeded violations.
find_program(BASH_EXECUTABLE bash REQUIRED)
add_test(NAME layering.includes
         COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layering.seeded_violation
         COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/seeded_violation_test.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh)
set_tests_properties(layering.includes layering.seeded_violation PROPERTIES LABELS layering)
