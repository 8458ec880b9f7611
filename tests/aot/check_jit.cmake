# Just-in-time kernels (docs/JIT.md), checked through safeplan (cmake -P):
#   -DSAFEPLAN=exe -DKERNEL_CACHE=dir (emptied first) -DMODE=plan|cache|system and
#   plan:   -DPROBLEM=file (a problem of a shipped model): planned with the linked kernels and
#           with the same model's kernels compiled just in time, the trajectory files must be
#           identical but for the solver's timing, bit for bit.
#   cache:  -DTRAJECTORY=file (a model with no shipped kernels): the first run compiles, the
#           second loads from the cache, a corrupted entry is reported and rebuilt, the entry
#           rebuilt loads again; every run prints the same output. (test_jit_kernels.cpp checks
#           the other kinds of damage.)
#   system: -DTRAJECTORY=file: the fallback (system compiler and dlopen) prints what Clang's
#           in-process kernels print.
#   parts:  -DPROBLEM=file (natural form) -DTAYLOR_PROBLEM=file (Taylor form): planning and
#           verifying the first never compiles the Taylor kernels; planning the second compiles
#           both parts before the solve; both summaries report the kernels' time.
cmake_minimum_required(VERSION 3.25)  # policies for if(): quoted arguments are not dereferenced

function(run OUT)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  list(JOIN ARGN " " command)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "`${command}` exited ${code}, expected 0:\n${out}${err}")
  endif()
  set(${OUT} "${out}" PARENT_SCOPE)
  set(${OUT}_err "${err}" PARENT_SCOPE)
  set(${OUT}_command "${command}" PARENT_SCOPE)
endfunction()

# Fails unless stderr of RESULT matches REGEX; WHAT says what the match means.
function(expect_stderr RESULT REGEX WHAT)
  if(NOT "${${RESULT}_err}" MATCHES "${REGEX}")
    message(FATAL_ERROR "`${${RESULT}_command}`: expected ${WHAT} (stderr matching '${REGEX}'), "
                        "got:\n${${RESULT}_err}")
  endif()
endfunction()

function(expect_same A B WHAT)
  if(NOT "${${A}}" STREQUAL "${${B}}")
    message(FATAL_ERROR "${WHAT}: `${${B}_command}` printed\n${${B}}\n"
                        "where `${${A}_command}` printed\n${${A}}")
  endif()
endfunction()

file(REMOVE_RECURSE ${KERNEL_CACHE})
set(jit ${CMAKE_COMMAND} -E env SAFEMOTION_CACHE=${KERNEL_CACHE} SAFEMOTION_JIT_TIMING=1)

if(MODE STREQUAL "plan")
  file(MAKE_DIRECTORY ${KERNEL_CACHE})
  set(aot_file ${KERNEL_CACHE}/aot.json)
  set(jit_file ${KERNEL_CACHE}/jit.json)
  run(aot ${CMAKE_COMMAND} -E env SAFEMOTION_KERNELS=aot ${SAFEPLAN} plan ${PROBLEM} -o ${aot_file})
  run(jit ${jit} SAFEMOTION_KERNELS=jit ${SAFEPLAN} plan ${PROBLEM} -o ${jit_file})
  expect_stderr(jit "kernels compiled in" "a just-in-time compile")
  foreach(kind aot jit)
    file(READ ${${kind}_file} text)
    # The solver's wall and CPU time differ from run to run; nothing else may.
    foreach(key seconds cpu_seconds)
      string(REGEX REPLACE "\"${key}\": [0-9.e+-]+" "\"${key}\": ..." text "${text}")
    endforeach()
    # How the kernels were obtained (linked, or just in time with its compile times) is the
    # one block that must differ: cut the solver's "kernels" block up to the key after it.
    string(FIND "${text}" "\"kernels\": {" from)
    string(FIND "${text}" "\"evaluations\": {" to)
    if(from EQUAL -1 OR to LESS from)
      message(FATAL_ERROR "${${kind}_file}: no solver.kernels block before solver.evaluations")
    endif()
    math(EXPR length "${to} - ${from}")
    string(SUBSTRING "${text}" ${from} ${length} block)
    string(REPLACE "${block}" "" text "${text}")
    set(${kind}_plan "${text}")
    set(${kind}_plan_command "safeplan plan ${PROBLEM} (${kind} kernels)")
    file(REMOVE ${${kind}_file})
  endforeach()
  if(NOT aot_plan MATCHES "\"control_points\"")
    message(FATAL_ERROR "${aot_file} holds no trajectory:\n${aot_plan}")
  endif()
  expect_same(aot_plan jit_plan "the just-in-time plan differs from the ahead-of-time one")
  message(STATUS "${PROBLEM}: the same plan, bit for bit, with linked and just-in-time kernels")
elseif(MODE STREQUAL "cache")
  set(eval_args eval ${TRAJECTORY} --s 0.375)
  run(first ${jit} ${SAFEPLAN} ${eval_args})
  expect_stderr(first "kernels compiled in" "a compile into an empty cache")
  run(second ${jit} ${SAFEPLAN} ${eval_args})
  expect_stderr(second "loaded from cache" "a cache hit on the second run")
  expect_same(first second "the kernels loaded from the cache print another result")

  file(GLOB entries ${KERNEL_CACHE}/*.kernels)
  list(LENGTH entries count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "expected one cache entry in ${KERNEL_CACHE} after an eval, got: "
                        "${entries}")
  endif()
  # Overwrite 32 bytes in the middle of the object (with text, not zeros, which might be there
  # already): the size is right, the checksum is not.
  file(SIZE ${entries} size)
  math(EXPR middle "${size} / 2")
  set(pattern ${KERNEL_CACHE}/pattern)
  file(WRITE ${pattern} "corrupted by check_jit.cmake!!!\n")
  execute_process(COMMAND dd if=${pattern} of=${entries} bs=1 seek=${middle} count=32 conv=notrunc
                  RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "dd could not corrupt ${entries} (${code})")
  endif()
  run(corrupt ${jit} ${SAFEPLAN} ${eval_args})
  set(reported "\\.kernels is unusable \\(a blob whose checksum does not match\\); regenerating")
  expect_stderr(corrupt "${reported}" "the corrupted entry reported")
  expect_stderr(corrupt "kernels compiled in" "a compile after the corrupted entry")
  expect_same(first corrupt "the kernels rebuilt after a corrupted entry print another result")

  run(again ${jit} ${SAFEPLAN} ${eval_args})
  expect_stderr(again "loaded from cache" "a cache hit on the rebuilt entry")
  expect_same(first again "the rebuilt cache entry prints another result")
  message(STATUS "${TRAJECTORY}: compiled, cached, a corrupted entry reported and rebuilt")
elseif(MODE STREQUAL "system")
  set(eval_args eval ${TRAJECTORY} --s 0.375)
  run(clang ${jit} SAFEMOTION_JIT_COMPILER=clang ${SAFEPLAN} ${eval_args})
  expect_stderr(clang "clang backend" "the in-process Clang backend")
  run(system ${jit} SAFEMOTION_JIT_COMPILER=system ${SAFEPLAN} ${eval_args})
  expect_stderr(system "system backend" "the system compiler backend")
  expect_same(clang system "the system compiler's kernels print another result than Clang's")
  message(STATUS "${TRAJECTORY}: the system compiler and dlopen give Clang's result")
elseif(MODE STREQUAL "parts")
  file(MAKE_DIRECTORY ${KERNEL_CACHE})
  set(natural_file ${KERNEL_CACHE}/natural.json)
  run(natural ${jit} SAFEMOTION_KERNELS=jit ${SAFEPLAN} plan ${PROBLEM} -o ${natural_file})
  expect_stderr(natural "values, Jacobian and interval kernels compiled in" "a compile")
  if("${natural_err}" MATCHES "Taylor")
    message(FATAL_ERROR "`${natural_command}` (natural form) compiled the Taylor kernels:\n"
                        "${natural_err}")
  endif()
  if(NOT "${natural}" MATCHES "\n  kernels     just in time, compiled in [0-9.]+ s [(]kernels")
    message(FATAL_ERROR "`${natural_command}`: no kernels line in the summary:\n${natural}")
  endif()
  file(READ ${natural_file} text)
  string(JSON origin GET "${text}" solver kernels origin)
  string(JSON parts LENGTH "${text}" solver kernels parts)
  if(NOT origin STREQUAL "just in time" OR NOT parts EQUAL 1)
    message(FATAL_ERROR "${natural_file}: solver.kernels is not one part just in time:\n${text}")
  endif()
  run(verified ${jit} SAFEMOTION_KERNELS=jit ${SAFEPLAN} verify ${natural_file})
  if("${verified_err}" MATCHES "Taylor")
    message(FATAL_ERROR "`${verified_command}` of a natural-form plan compiled the Taylor kernels:"
                        "\n${verified_err}")
  endif()

  run(taylor ${jit} SAFEMOTION_KERNELS=jit ${SAFEPLAN} plan ${TAYLOR_PROBLEM}
      -o ${KERNEL_CACHE}/taylor.json)
  expect_stderr(taylor "Taylor kernels compiled in" "a compile of the Taylor kernels")
  set(both "kernels     just in time, compiled in [0-9.]+ s [(]kernels [0-9.]+ s, taylor [0-9.]+ s")
  if(NOT "${taylor}" MATCHES "${both}")
    message(FATAL_ERROR "`${taylor_command}`: the summary does not report both parts compiled "
                        "before the solve:\n${taylor}")
  endif()
  message(STATUS "natural form: no Taylor kernels compiled to plan and verify; Taylor form: "
                 "both parts compiled before the solve")
else()
  message(FATAL_ERROR "check_jit.cmake: MODE must be plan, cache, system or parts, got '${MODE}'")
endif()
