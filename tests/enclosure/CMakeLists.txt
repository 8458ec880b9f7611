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
add_executable(test_form_enclosure ${CMAKE_CURRENT_SOURCE_DIR}/test_form_enclosure.cpp)
target_link_libraries(test_form_enclosure PRIVATE safemotion_shipped GTest::gtest_main)
target_compile_definitions(test_form_enclosure PRIVATE
                           SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_form_enclosure TEST_PREFIX "enclosure." DISCOVERY_MODE PRE_TEST
                     NO_PRETTY_VALUES PROPERTIES LABELS enclosure TIMEOUT 300)

# Constant folding of underflowing products, squares and quotients keeps an enclosure (MPFR).
add_executable(test_fold_enclosure test_fold_enclosure.cpp)
target_include_directories(test_fold_enclosure PRIVATE ${PROJECT_SOURCE_DIR} ${MPFI_INCLUDE_DIR})
target_link_libraries(test_fold_enclosure PRIVATE safemotion_codegen ${MPFR_LIBRARY} ${GMP_LIBRARY}
                      GTest::gtest_main)
gtest_discover_tests(test_fold_enclosure TEST_PREFIX "enclosure." PROPERTIES LABELS enclosure)
