# Hostile input beyond what the fuzzers reach (docs/LIMITS.md, docs/FUZZING.md): inputs too large,
# too deep or endless, generated on the fly (never committed), and symbolic links planted where
# the tools write.
find_program(BASH_EXECUTABLE bash REQUIRED)
if(SAFEMOTION_SANITIZE)
  set(sanitized 1)
else()
  set(sanitized 0)
endif()
add_test(NAME hostile.limits
  COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/limits_test.sh $<TARGET_FILE:safegen>
          $<TARGET_FILE:safeplan> ${PROJECT_SOURCE_DIR} ${sanitized})
add_test(NAME hostile.output_safety
  COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.sh
          $<TARGET_FILE:safegen> $<TARGET_FILE:safeplan> ${PROJECT_SOURCE_DIR})
set_tests_properties(hostile.limits hostile.output_safety PROPERTIES LABELS hostile TIMEOUT 600)
