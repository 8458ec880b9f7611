find_package(GTest REQUIRED)
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/SafemotionKernels.cmake)

# Kernels of the small test models, generated at build time (the shipped HOAP-3 kernels come
# from generated/). tests/kernel_registry.hpp lists them all for the kernel tests.
safemotion_generate_kernels(pendulum2 URDF ${PROJECT_SOURCE_DIR}/models/test/pendulum2.urdf
  ROOT base TIP tip OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/kernels/pendulum2)
safemotion_generate_kernels(arm3d URDF ${PROJECT_SOURCE_DIR}/models/test/arm3d.urdf
  ROOT base_link TIP tool OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/kernels/arm3d)
add_library(safemotion_test_kernels INTERFACE)
target_link_libraries(safemotion_test_kernels INTERFACE
  pendulum2_kernels arm3d_kernels hoap3_sagittal_kernels hoap3_legs_kernels safemotion_codegen)
target_include_directories(safemotion_test_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(safemotion_test_kernels INTERFACE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(tools)
add_subdirectory(performance)
add_subdirectory(frontend)
add_subdirectory(correctness)
add_subdirectory(error)
add_subdirectory(enclosure)
add_subdirectory(golden)
add_subdirectory(runtime)
add_subdirectory(planner)
add_subdirectory(multistart)
add_subdirectory(aot)
add_subdirectory(experiments)
add_subdirectory(layering)
add_subdirectory(fuzz)
add_subdirectory(hostile)
