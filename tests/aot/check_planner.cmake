# Checks an ahead-of-time planner executable (cmake -P):
#   -DPLANNER=exe        the planner safemotion_add_planner built for the robot of TRAJECTORY
#   -DSAFEPLAN=exe       plain safeplan (shipped kernels only)
#   -DTRAJECTORY=file    a trajectory of that robot
#   -DJOINTS=n           its number of moving joints
#   -DSHIPPED=file       a trajectory of a shipped model (models/hoap3/reference_step.json)
#   -DKERNEL_CACHE=dir   a kernel cache directory this check may empty (with -DJIT=ON)
#   -DJIT=ON             also compile the robot's kernels just in time with plain safeplan and
#                        require the very same output, byte for byte (docs/JIT.md)
#   -DINCLUDE_DIR=dir    with JIT: the headers the just-in-time kernels include (optional)
# The planner must evaluate and bound the robot with its own kernels (SAFEMOTION_KERNELS=aot:
# no just-in-time fallback), the value at a time inside the interval must lie in the bound, the
# shipped models must still work, and plain safeplan without its fallback must reject the robot.
cmake_minimum_required(VERSION 3.25)  # policies for if(): quoted arguments are not dereferenced

function(run OUT)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  list(JOIN ARGN " " command)
  set(${OUT}_code "${code}" PARENT_SCOPE)
  set(${OUT} "${out}" PARENT_SCOPE)
  set(${OUT}_err "${err}" PARENT_SCOPE)
  set(${OUT}_command "${command}" PARENT_SCOPE)
endfunction()

function(expect_success RESULT)
  if(NOT "${${RESULT}_code}" STREQUAL "0")
    message(FATAL_ERROR "`${${RESULT}_command}` exited ${${RESULT}_code}, expected 0:\n"
                        "${${RESULT}}${${RESULT}_err}")
  endif()
endfunction()

set(aot ${CMAKE_COMMAND} -E env SAFEMOTION_KERNELS=aot)
set(bound_args bound ${TRAJECTORY} --from 0.25 --to 0.5)
set(eval_args eval ${TRAJECTORY} --s 0.375)

run(bound ${aot} ${PLANNER} ${bound_args})
expect_success(bound)
run(value ${aot} ${PLANNER} ${eval_args})
expect_success(value)

string(JSON joints LENGTH "${value}" torque)
if(NOT joints EQUAL JOINTS)
  message(FATAL_ERROR "eval: expected ${JOINTS} torques (one per moving joint), got ${joints}")
endif()
math(EXPR last "${JOINTS} - 1")
foreach(i RANGE ${last})
  string(JSON v GET "${value}" torque ${i})
  string(JSON lo GET "${bound}" torque ${i} 0)
  string(JSON hi GET "${bound}" torque ${i} 1)
  if(v LESS lo OR v GREATER hi)
    message(FATAL_ERROR "torque[${i}] = ${v} at s = 0.375 lies outside its bound [${lo}, ${hi}] "
                        "over [0.25, 0.5]")
  endif()
endforeach()

run(shipped ${aot} ${PLANNER} bound ${SHIPPED} --from 0 --to 0.1)
expect_success(shipped)

run(plain ${aot} ${SAFEPLAN} ${bound_args})
if(NOT plain_code EQUAL 2 OR NOT plain_err MATCHES "no shipped kernel set matches")
  message(FATAL_ERROR "`SAFEMOTION_KERNELS=aot ${plain_command}` exited ${plain_code}: expected 2 "
                      "and a missing-kernels message (the robot's kernels must come from the "
                      "planner's own registry):\n${plain_err}")
endif()
message(STATUS "${PLANNER}: robot bounded and evaluated consistently, shipped models still load")

if(JIT)
  file(REMOVE_RECURSE ${KERNEL_CACHE})
  set(jit ${CMAKE_COMMAND} -E env SAFEMOTION_KERNELS=jit SAFEMOTION_CACHE=${KERNEL_CACHE}
      SAFEMOTION_JIT_TIMING=1)
  if(INCLUDE_DIR)
    list(APPEND jit SAFEMOTION_INCLUDE_DIR=${INCLUDE_DIR})
  endif()
  foreach(what bound value)
    if(what STREQUAL "bound")
      run(jit_${what} ${jit} ${SAFEPLAN} ${bound_args})
    else()
      run(jit_${what} ${jit} ${SAFEPLAN} ${eval_args})
    endif()
    expect_success(jit_${what})
    if(NOT jit_${what}_err MATCHES "safeplan: jit: values, Jacobian and interval kernels")
      message(FATAL_ERROR "`${jit_${what}_command}` did not report just-in-time kernels:\n"
                          "${jit_${what}_err}")
    endif()
    if(NOT "${jit_${what}}" STREQUAL "${${what}}")
      message(FATAL_ERROR "`${jit_${what}_command}` (just in time) differs from the "
                          "ahead-of-time planner's output:\n--- ahead of time\n${${what}}\n"
                          "--- just in time\n${jit_${what}}")
    endif()
  endforeach()
  message(STATUS "${SAFEPLAN}: just-in-time kernels give the planner's output bit for bit")
endif()
