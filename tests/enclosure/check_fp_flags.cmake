# runtime/numeric/interval.hpp must refuse to compile under every value-changing floating-point option
# the compiler reveals, and compile without them. Run as
#   cmake -DCXX=<compiler> -DKIND=gcc|clang -DSOURCE_DIR=<repo> -DWORK_DIR=<dir> -P check_fp_flags.cmake
# Each flag set is one compiler invocation (-fsyntax-only: the refusal is an #error). The flags a
# compiler does not reveal (clang 14 has no macro for -freciprocal-math and others; gcc ignores
# -fassociative-math alone) must leave the header's code sound: a containment probe compiled
# with them runs (clang: the header's float_control region; docs/INTERVALS.md).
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

# The containment probe for the options the compiler does not reveal: quotients and products of
# random doubles, by the header's operators, checked exactly with fma (the sign of lo * y - x is
# that of fma(lo, y, -x)). Compiled with the options and run: it exits 1 on any escape.
set(containment "${WORK_DIR}/containment.cpp")
file(WRITE "${containment}" [=[
#include <cmath>
#include <cstdio>
#include <random>

#include "runtime/numeric/interval.hpp"

using safemotion::Interval;

// x / y in [q.lo, q.hi] for y > 0, exactly: q.lo * y <= x <= q.hi * y.
static bool quotient_in(double x, double y, Interval q) {
  return std::fma(q.lo, y, -x) <= 0.0 && std::fma(q.hi, y, -x) >= 0.0;
}
// x * y in [p.lo, p.hi], exactly.
static bool product_in(double x, double y, Interval p) {
  return -std::fma(x, y, -p.lo) <= 0.0 && std::fma(x, y, -p.hi) <= 0.0;
}

// Many quotients by one divisor: under -freciprocal-math the compiler computes 1 / c once and
// multiplies, two roundings where the bound allows one (without the header's float_control
// region, clang 14 let 31,167 of 2,848,000 checks fail in this probe).
__attribute__((noinline)) void divide_all(const double* x, double c, Interval* out, int n) {
  for (int i = 0; i < n; ++i) out[i] = Interval(x[i]) / c;
}

int main() {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> m(1.0, 2.0);
  std::uniform_int_distribution<int> e(-40, 40);
  long escapes = 0;
  static double xs[4096];
  static Interval qs[4096];
  for (int round = 0; round < 500; ++round) {
    const double c = m(rng);
    for (double& v : xs) v = m(rng);
    divide_all(xs, c, qs, 4096);
    for (int i = 0; i < 4096; ++i) escapes += !quotient_in(xs[i], c, qs[i]);
  }
  for (long i = 0; i < 200000; ++i) {
    const double x0 = std::ldexp(m(rng), e(rng)) * (i % 2 ? 1.0 : -1.0);
    const double x1 = x0 + std::fabs(x0) * m(rng) * 1e-6;
    const double y0 = std::ldexp(m(rng), e(rng)), y1 = y0 * (1.0 + m(rng) * 1e-6);
    const Interval x(x0, x1), y(y0, y1);
    const Interval q = x / y, p = x * y;
    for (const double a : {x0, x1})
      for (const double b : {y0, y1}) escapes += !quotient_in(a, b, q) + !product_in(a, b, p);
  }
  std::printf("%ld escapes\n", escapes);
  return escapes == 0 ? 0 : 1;
}
]=])

# Sets ${out_rc} and ${out_log} for compiling and running the containment probe with FLAGS.
function(run_containment flags out_rc out_log)
  separate_arguments(flag_list UNIX_COMMAND "${flags}")
  set(exe "${WORK_DIR}/containment")
  execute_process(
    COMMAND "${CXX}" -std=c++17 -O2 -ffp-contract=off -I "${SOURCE_DIR}" ${flag_list}
            "${containment}" -o "${exe}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    execute_process(COMMAND "${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  endif()
  set(${out_rc} "${rc}" PARENT_SCOPE)
  set(${out_log} "${out}${err}" PARENT_SCOPE)
endfunction()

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
    # Not refused: then the header's own code must stay sound under it.
    run_containment("${flags}" rc log)
    if(rc EQUAL 0)
      message(STATUS "${KIND}: not revealed by the compiler; the header stays sound: ${flags}")
    else()
      string(APPEND failures "  ${flags}: not refused, and the header's results escape:\n${log}\n")
    endif()
  else()
    message(STATUS "${KIND}: now refused (update docs/INTERVALS.md): ${flags}")
  endif()
endforeach()

if(failures)
  message(FATAL_ERROR "${CXX} (${KIND}):\n${failures}")
endif()
