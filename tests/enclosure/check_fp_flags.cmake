# runtime/numeric/interval.hpp must refuse to compile under every value-changing floating-point option
# the compiler reveals, and compile without them. Run as
#   cmake -DCXX=<compiler> -DKIND=gcc|clang -DSOURCE_DIR=<repo> -DWORK_DIR=<dir> -P check_fp_flags.cmake
# Each flag set is one compiler invocation (-fsyntax-only: the refusal is an #error). The flags a
# compiler does not reveal (clang 14 has no macro for -freciprocal-math and others; gcc ignores
# -fassociative-math alone) are compiled and listed, not judged: docs/INTERVALS.md says what
# guards against them instead.
foreach(var CXX KIND SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_fp_flags.cmake: -D${var}=... is required")
  endif()
endforeach()

if(KIND STREQUAL "gcc")
  set(refused
      "-ffast-math" "-Ofast" "-funsafe-math-optimizations" "-freciprocal-math" "-fno-signed-zeros"
      "-ffinite-math-only" "-fassociative-math -fno-signed-zeros -fno-trapping-math")
  # gcc ignores -fassociative-math alone ("disabled; other options take precedence").
  set(unrefused "-fassociative-math")
elseif(KIND STREQUAL "clang")
  set(refused "-ffast-math" "-Ofast" "-ffp-model=fast" "-ffinite-math-only"
              "-fno-honor-nans -fno-honor-infinities")
  set(unrefused
      "-freciprocal-math" "-fassociative-math -fno-signed-zeros -fno-trapping-math"
      "-fno-signed-zeros" "-funsafe-math-optimizations" "-fapprox-func" "-fno-honor-nans"
      "-fno-honor-infinities" "-ffast-math -fno-finite-math-only")
else()
  message(FATAL_ERROR "check_fp_flags.cmake: KIND must be gcc or clang, got '${KIND}'")
endif()

file(MAKE_DIRECTORY "${WORK_DIR}")
set(probe "${WORK_DIR}/probe.cpp")
file(WRITE "${probe}" "#include \"runtime/numeric/interval.hpp\"\n"
                      "int main() { return safemotion::Interval(1.0).lo == 1.0 ? 0 : 1; }\n")

# Sets ${out_rc} and ${out_log} for compiling the probe with FLAGS (one string, space-separated).
function(compile_probe flags out_rc out_log)
  separate_arguments(flag_list UNIX_COMMAND "${flags}")
  execute_process(
    COMMAND "${CXX}" -std=c++17 -ffp-contract=off -fsyntax-only -I "${SOURCE_DIR}" ${flag_list}
            "${probe}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_rc} "${rc}" PARENT_SCOPE)
  set(${out_log} "${out}${err}" PARENT_SCOPE)
endfunction()

set(failures "")
compile_probe("" rc log)
if(NOT rc EQUAL 0)
  string(APPEND failures "  without extra flags the probe does not compile (rc ${rc}):\n${log}\n")
else()
  message(STATUS "${KIND}: compiles without extra flags")
endif()

foreach(flags IN LISTS refused)
  compile_probe("${flags}" rc log)
  if(rc EQUAL 0)
    string(APPEND failures "  ${flags}: compiled, but runtime/numeric/interval.hpp must refuse it\n")
  elseif(NOT log MATCHES "runtime/numeric/interval.hpp (is not sound|needs IEEE 754)")
    string(APPEND failures "  ${flags}: failed, but not by the header's #error:\n${log}\n")
  else()
    message(STATUS "${KIND}: refused ${flags}")
  endif()
endforeach()

foreach(flags IN LISTS unrefused)
  compile_probe("${flags}" rc log)
  if(rc EQUAL 0)
    message(STATUS "${KIND}: not revealed by the compiler, compiles: ${flags}")
  else()
    message(STATUS "${KIND}: now refused (update docs/INTERVALS.md): ${flags}")
  endif()
endforeach()

if(failures)
  message(FATAL_ERROR "${CXX} (${KIND}):\n${failures}")
endif()
