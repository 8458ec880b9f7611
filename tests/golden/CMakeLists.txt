# Golden tests: every shipped kernel set in generated/ is regenerated into the build tree with the
# exact safegen arguments generated/CMakeLists.txt records (generated/NAME.args) and compared byte
# for byte with the committed copy; golden.self_test checks that the checker notices tampering.
# Determinism: the same model, or the same URDF with its elements reordered, gives the same bytes.
find_program(BASH_EXECUTABLE bash REQUIRED)
set(GOLDEN_CHECKER ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.sh)

foreach(name IN LISTS SAFEMOTION_SHIPPED_KERNELS)
  add_test(NAME golden.${name}
           COMMAND ${BASH_EXECUTABLE} ${GOLDEN_CHECKER} $<TARGET_FILE:safegen> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/generated/${name}.args ${PROJECT_SOURCE_DIR}/generated/${name}
                   ${CMAKE_CURRENT_BINARY_DIR}/out/${name} ${CMAKE_BINARY_DIR})
  set_tests_properties(golden.${name} PROPERTIES TIMEOUT 120 LABELS golden)
endforeach()

list(GET SAFEMOTION_SHIPPED_KERNELS 0 self_test_kernel)
add_test(NAME golden.self_test
         COMMAND ${BASH_EXECUTABLE} ${GOLDEN_CHECKER} --self-test $<TARGET_FILE:safegen>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated/${self_test_kernel}.args
                 ${PROJECT_SOURCE_DIR}/generated/${self_test_kernel}
                 ${CMAKE_CURRENT_BINARY_DIR}/self_test ${CMAKE_BINARY_DIR})
set_tests_properties(golden.self_test PROPERTIES TIMEOUT 120 LABELS golden)

# TinyXML (already a dependency of urdfdom) reorders the URDF elements.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)

add_executable(test_determinism test_determinism.cpp)
target_include_directories(test_determinism PRIVATE ${TINYXML_INCLUDE_DIR})
target_link_libraries(test_determinism PRIVATE safemotion_codegen ${TINYXML_LIBRARY}
                                               GTest::gtest_main)
target_compile_definitions(test_determinism PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_determinism TEST_PREFIX "determinism." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS determinism)

# SHA-256, the hash that matches kernels to a model (codegen/sha256.hpp).
add_executable(test_sha256 test_sha256.cpp)
target_link_libraries(test_sha256 PRIVATE safemotion_codegen GTest::gtest_main)
gtest_discover_tests(test_sha256 TEST_PREFIX "hash." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS determinism)
