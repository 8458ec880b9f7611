# Fuzz harnesses, one per reader of a user's file (docs/FUZZING.md). Each harness is one source
# file defining LLVMFuzzerTestOneInput, built two ways:
#  - with SAFEMOTION_FUZZ (a clang build in its own directory, build-fuzz): the libFuzzer program
#    fuzz_NAME, and the test fuzz.run.NAME that fuzzes it for SAFEMOTION_FUZZ_SECONDS with a fixed
#    seed, from the corpus corpus/NAME/ with the dictionary dicts/NAME.dict;
#  - in the normal test build: fuzz_replay_NAME (the harness and replay_main.cpp, no libFuzzer),
#    and one test fuzz.replay.NAME.FILE per file of corpus/NAME/ (seeds and every finding).
set(SAFEMOTION_FUZZ_HARNESSES urdf_chain problem trajectory results_csv kernel_cache)
set(SAFEMOTION_FUZZ_SECONDS 25 CACHE STRING "how long each fuzz.run test fuzzes (seconds)")

# The shipped kernels are generated code the harnesses only call: compiled without coverage or
# sanitizers, they build in a fraction of the time (the 12-joint Jacobian is 685 kB of C++).
if(SAFEMOTION_FUZZ)
  foreach(kernels IN LISTS SAFEMOTION_SHIPPED_KERNELS)
    target_compile_options(${kernels}_kernels PRIVATE -fno-sanitize=all)
  endforeach()
endif()

# What each harness links besides its own source.
set(urdf_chain_LIBS safemotion_codegen)
set(problem_LIBS safemotion_planner safemotion_shipped)
set(trajectory_LIBS safemotion_planner safemotion_shipped)
set(results_csv_LIBS safemotion_multistart)
set(kernel_cache_LIBS safemotion_runtime)
set(kernel_cache_SOURCES ${PROJECT_SOURCE_DIR}/runtime/kernels/jit/kernel_cache.cpp)

foreach(name IN LISTS SAFEMOTION_FUZZ_HARNESSES)
  if(SAFEMOTION_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp ${${name}_SOURCES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp ${${name}_SOURCES})
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE SAFEMOTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${${name}_LIBS})
  list(APPEND fuzz_targets ${target})

  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(SAFEMOTION_FUZZ)
    add_test(NAME fuzz.run.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}> ${corpus}
                     ${CMAKE_CURRENT_SOURCE_DIR}/dicts/${name}.dict ${SAFEMOTION_FUZZ_SECONDS}
                     ${CMAKE_CURRENT_BINARY_DIR}/runs/${name})
    math(EXPR timeout "${SAFEMOTION_FUZZ_SECONDS} + 300")
    set_tests_properties(fuzz.run.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
  else()
    file(GLOB inputs CONFIGURE_DEPENDS ${corpus}/*)
    foreach(input IN LISTS inputs)
      get_filename_component(file ${input} NAME)
      add_test(NAME fuzz.replay.${name}.${file} COMMAND ${target} ${input})
      set_tests_properties(fuzz.replay.${name}.${file} PROPERTIES LABELS fuzz TIMEOUT 60)
    endforeach()
  endif()
endforeach()
add_custom_target(safemotion_fuzzers DEPENDS ${fuzz_targets})
