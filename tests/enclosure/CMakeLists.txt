# Enclosure tests: interval results must contain the exact range. The interval arithmetic is
# checked against MPFI (Debian: libmpfi-dev, which brings MPFR and GMP).
find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

add_executable(test_interval_mpfi test_interval_mpfi.cpp test_interval_register.cpp)
target_include_directories(test_interval_mpfi PRIVATE ${PROJECT_SOURCE_DIR} ${MPFI_INCLUDE_DIR})
target_link_libraries(test_interval_mpfi PRIVATE ${MPFI_LIBRARY} ${MPFR_LIBRARY} ${GMP_LIBRARY}
                      GTest::gtest_main)
gtest_discover_tests(test_interval_mpfi PROPERTIES LABELS enclosure)

# Interval kernels against sampled double kernels.
include(${CMAKE_CURRENT_SOURCE_DIR}/kernel_enclosure.cmake)

# Inclusion forms over normalised time (PieceEnclosure natural, centred and Taylor, and the
# uniform and adaptive bounders) against dense samples of random trajectories of the shipped
# kernels. SAFEMOTION_SEED and SAFEMOTION_ENCLOSURE_SAMPLES as for test_kernel_enclosure.
add_executable(test_form_enclosure ${CMAKE_CURRENT_SOURCE_DIR}/test_form_enclosure.cpp
                                   ${CMAKE_CURRENT_SOURCE_DIR}/test_bound_enclosure.cpp)
target_link_libraries(test_form_enclosure PRIVATE safemotion_shipped GTest::gtest_main)
target_compile_definitions(test_form_enclosure PRIVATE
                           SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_form_enclosure TEST_PREFIX "enclosure." DISCOVERY_MODE PRE_TEST
                     NO_PRETTY_VALUES PROPERTIES LABELS enclosure TIMEOUT 300)

# runtime/numeric/interval.hpp refuses every value-changing floating-point option the compiler reveals
# (-ffast-math and its parts), with gcc and with clang 14 where installed.
find_program(SAFEMOTION_GXX NAMES g++-12 g++)
find_program(SAFEMOTION_CLANGXX NAMES clang++-14 clang++)
foreach(kind gcc clang)
  set(cxx ${SAFEMOTION_GXX})
  if(kind STREQUAL "clang")
    set(cxx ${SAFEMOTION_CLANGXX})
  endif()
  if(NOT cxx)
    message(STATUS "enclosure.fp_flags_refused.${kind}: no compiler found, test not added")
    continue()
  endif()
  add_test(NAME enclosure.fp_flags_refused.${kind}
           COMMAND ${CMAKE_COMMAND} -DCXX=${cxx} -DKIND=${kind} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fp_flags_${kind}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fp_flags.cmake)
  set_tests_properties(enclosure.fp_flags_refused.${kind} PROPERTIES LABELS enclosure TIMEOUT 120)
endforeach()

# Constant folding of underflowing products, squares and quotients keeps an enclosure (MPFR).
add_executable(test_fold_enclosure test_fold_enclosure.cpp)
target_include_directories(test_fold_enclosure PRIVATE ${PROJECT_SOURCE_DIR} ${MPFI_INCLUDE_DIR})
target_link_libraries(test_fold_enclosure PRIVATE safemotion_codegen ${MPFR_LIBRARY} ${GMP_LIBRARY}
                      GTest::gtest_main)
gtest_discover_tests(test_fold_enclosure TEST_PREFIX "enclosure." PROPERTIES LABELS enclosure)
