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

# NAME_model_text() for a model whose canonical text needs every escape and is longer than the
# 65536 characters a C++ string literal may portably hold: pendulum2 under a robot name with
# quotes, a backslash, a trigraph, a tab, a newline, UTF-8 and 72000 more characters. The kernels
# compile with the usual -Wall -Wextra -Werror -pedantic; clang, which warns about overlong
# literals under -pedantic, checks the values kernel too when it is installed.
file(READ ${PROJECT_SOURCE_DIR}/models/test/pendulum2.urdf pendulum2_urdf)
string(REPEAT "0123456789abcdef" 4500 long_tail)
string(REPLACE "<robot name=\"pendulum2\">"
       "<robot name=\"odd &quot;name&quot; \\ ??= tab&#9;newline&#10;é ${long_tail}\">"
       odd_name_urdf "${pendulum2_urdf}")
if(odd_name_urdf STREQUAL pendulum2_urdf)
  message(FATAL_ERROR "tests/golden: the robot element of pendulum2.urdf was not found")
endif()
set(odd_name_urdf_file ${CMAKE_CURRENT_BINARY_DIR}/odd_name.urdf)
file(WRITE ${odd_name_urdf_file} "${odd_name_urdf}")
set(odd_name_dir ${CMAKE_CURRENT_BINARY_DIR}/kernels/odd_name)
safemotion_generate_kernels(odd_name URDF ${odd_name_urdf_file} ROOT base TIP tip
  OUTPUT_DIR ${odd_name_dir})

add_executable(test_model_text test_model_text.cpp)
target_link_libraries(test_model_text PRIVATE odd_name_kernels pendulum2_kernels
                                               safemotion_codegen GTest::gtest_main)
target_compile_definitions(test_model_text PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   ODD_NAME_URDF="${odd_name_urdf_file}")
gtest_discover_tests(test_model_text TEST_PREFIX "golden." DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS golden)

find_program(CLANGXX_EXECUTABLE NAMES clang++ clang++-14)
if(CLANGXX_EXECUTABLE)
  add_test(NAME golden.model_text_pedantic_clang
           COMMAND ${CLANGXX_EXECUTABLE} -std=c++17 -fsyntax-only -Wall -Wextra -Werror -pedantic
                   -I${PROJECT_SOURCE_DIR} -I${odd_name_dir} ${odd_name_dir}/odd_name_values.cpp)
  set_tests_properties(golden.model_text_pedantic_clang PROPERTIES LABELS golden)
endif()

# Names that would inject code if written raw into comments (tests/golden/hostile_names.urdf):
# the kernels compile warning-free with trigraphs on, compute pendulum2's bits, and safegen
# info / eval print valid output (check_hostile_names.sh).
find_program(JQ_EXECUTABLE jq)
if(JQ_EXECUTABLE)
  add_test(NAME golden.hostile_names
           COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_hostile_names.sh
                   $<TARGET_FILE:safegen> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/hostile_names ${CMAKE_CXX_COMPILER}
                   $<$<BOOL:${CLANGXX_EXECUTABLE}>:${CLANGXX_EXECUTABLE}>)
  set_tests_properties(golden.hostile_names PROPERTIES TIMEOUT 300 LABELS golden)
else()
  message(WARNING "jq not found: golden.hostile_names is not run")
endif()
