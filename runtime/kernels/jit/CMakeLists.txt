# Just-in-time kernels (docs/JIT.md): for a model with no kernels linked in, generate them and
# compile them while the program runs, in-process with the Clang/LLVM 14 libraries when they are
# found (and SAFEMOTION_JIT is ON), else with the system compiler and dlopen.
option(SAFEMOTION_JIT "Compile kernels in-process with the Clang/LLVM 14 libraries" ON)
include(GNUInstallDirs)

add_library(safemotion_jit
  jit_kernels.cpp
  kernel_sources.cpp
  kernel_cache.cpp
  system_backend.cpp
)
target_link_libraries(safemotion_jit PUBLIC safemotion_runtime PRIVATE ${CMAKE_DL_LIBS})
# Where the kernels' #include "runtime/numeric/interval.hpp" is found: this source tree, or the
# installed headers (kernel_sources.cpp tries both, after $SAFEMOTION_INCLUDE_DIR).
target_compile_definitions(safemotion_jit PRIVATE
  SAFEMOTION_JIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFEMOTION_JIT_INSTALL_INCLUDE_DIR="${CMAKE_INSTALL_FULL_INCLUDEDIR}")

if(SAFEMOTION_JIT)
  find_package(LLVM 14 CONFIG QUIET)
  if(LLVM_FOUND)
    find_package(Clang CONFIG QUIET HINTS "${LLVM_DIR}/../clang")
  endif()
endif()
if(SAFEMOTION_JIT AND LLVM_FOUND AND Clang_FOUND)
  target_sources(safemotion_jit PRIVATE clang_backend.cpp)
  target_include_directories(safemotion_jit SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS}
                             ${CLANG_INCLUDE_DIRS})
  separate_arguments(llvm_definitions UNIX_COMMAND "${LLVM_DEFINITIONS}")
  target_compile_definitions(safemotion_jit PRIVATE ${llvm_definitions}
    SAFEMOTION_CLANG_EXECUTABLE="${LLVM_TOOLS_BINARY_DIR}/clang")
  # By file, not by imported target, so the exported package does not need LLVM's CMake files.
  foreach(lib clang-cpp LLVM)
    get_target_property(location ${lib} IMPORTED_LOCATION_RELEASE)
    target_link_libraries(safemotion_jit PRIVATE ${location})
  endforeach()
  set(SAFEMOTION_JIT_BACKEND clang CACHE INTERNAL "the just-in-time compiler")
  message(STATUS "safemotion: just-in-time kernels by clang ${LLVM_PACKAGE_VERSION} in-process "
                 "(LLJIT)")
else()
  target_sources(safemotion_jit PRIVATE no_clang_backend.cpp)
  set(SAFEMOTION_JIT_BACKEND system CACHE INTERNAL "the just-in-time compiler")
  message(STATUS "safemotion: just-in-time kernels by the system compiler and dlopen")
endif()
