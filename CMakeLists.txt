cmake_minimum_required(VERSION 3.25)
project(safemotion VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SAFEMOTION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SAFEMOTION_BUILD_TESTS "Build the test suite (needs GoogleTest, KDL, MPFI)" ON)
option(SAFEMOTION_FUZZ "Build the libFuzzer harnesses of tests/fuzz/ instead of the test suite (clang)" OFF)

# Never -ffast-math or any part of it: -fno-fast-math comes after CMAKE_CXX_FLAGS on every compile
# line and switches them all off again (clang reveals -freciprocal-math, -fassociative-math,
# -fno-signed-zeros to no macro, so runtime/numeric/interval.hpp cannot refuse them itself). No
# contraction, so results are reproducible across compilers.
add_compile_options(-Wall -Wextra -fno-fast-math -ffp-contract=off)
if(SAFEMOTION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# Everything instrumented for libFuzzer's coverage and checked by the sanitizers; only the
# harnesses link libFuzzer's main (tests/fuzz/CMakeLists.txt). docs/FUZZING.md.
if(SAFEMOTION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SAFEMOTION_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# The kernel sets shipped in generated/ and linked into the runtime.
set(SAFEMOTION_SHIPPED_KERNELS hoap3_sagittal hoap3_legs)

add_subdirectory(runtime)
add_subdirectory(frontend)
add_subdirectory(codegen)
add_subdirectory(generated)
include(cmake/SafemotionPackage.cmake)

if(SAFEMOTION_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(SAFEMOTION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
