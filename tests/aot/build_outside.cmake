# Configures and builds tests/aot/outside against the package installed in PREFIX, from an empty
# build directory BINARY, then checks its planner like the in-tree one (check_planner.cmake),
# and the installed safeplan's just-in-time kernels (from the installed headers) against it.
file(REMOVE_RECURSE ${BINARY})
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
          -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
          "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" -DROBOT_URDF=${ROBOT_URDF}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "configuring the outside project failed (${code}):\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} -j1
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "building the outside project failed (${code}):\n${out}")
endif()
set(PLANNER ${BINARY}/pendulum_planner)
set(SAFEPLAN ${PREFIX}/bin/safeplan)
set(JIT ON)
set(KERNEL_CACHE ${BINARY}/kernel-cache)
set(INCLUDE_DIR ${PREFIX}/include/safemotion)
include(${CMAKE_CURRENT_LIST_DIR}/check_planner.cmake)
