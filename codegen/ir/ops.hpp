// The one table of operations. Every pass, the interpreter and every emitter take an
// operation's meaning from here: its arity, its value rule, its derivative rule (the partial
// derivative with respect to each argument, in terms of the arguments a, b and the result r)
// and the C++ spelling the emitters use. Adding an operation means adding one row.
#pragma once

#include <cmath>
#include <cstdint>

#include "runtime/numeric/interval.hpp"

namespace safemotion::codegen {

enum class Op : std::uint8_t { Const, Input, Add, Sub, Mul, Neg, Div, Square, Sin, Cos };
constexpr int kOpCount = 10;

struct OpInfo {
  const char* name;  // in dumps
  int arity;
  bool commutative;  // f(a, b) == f(b, a) for all reals: arguments are put in id order
  /// C++ for the value, with {a} and {b} the arguments (double and interval kernels alike).
  const char* value_cpp;
  /// C++ for d r / d a and d r / d b, in {a}, {b}, {r}; empty when the argument does not exist.
  const char* partial_cpp[2];
  double (*value)(double a, double b);
  /// Partial derivatives with respect to a and b at (a, b) with result r.
  void (*partials)(double a, double b, double r, double out[2]);
  /// The interval rule: an enclosure of the value over boxes a and b
  /// (runtime/numeric/interval.hpp).
  Interval (*enclose)(Interval a, Interval b);
};

namespace ops_detail {
inline double zero(double, double) { return 0.0; }
inline void no_partials(double, double, double, double out[2]) { out[0] = out[1] = 0.0; }
inline Interval no_interval(Interval, Interval) { return Interval::empty(); }
}  // namespace ops_detail

// clang-format off
inline constexpr OpInfo kOps[kOpCount] = {
  {"const",  0, false, "",            {"", ""},              ops_detail::zero, ops_detail::no_partials, ops_detail::no_interval},
  {"input",  0, false, "",            {"", ""},              ops_detail::zero, ops_detail::no_partials, ops_detail::no_interval},
  {"add",    2, true,  "{a} + {b}",   {"1", "1"},
   [](double a, double b) { return a + b; },
   [](double, double, double, double o[2]) { o[0] = 1.0; o[1] = 1.0; },
   [](Interval a, Interval b) { return a + b; }},
  {"sub",    2, false, "{a} - {b}",   {"1", "-1"},
   [](double a, double b) { return a - b; },
   [](double, double, double, double o[2]) { o[0] = 1.0; o[1] = -1.0; },
   [](Interval a, Interval b) { return a - b; }},
  {"mul",    2, true,  "{a} * {b}",   {"{b}", "{a}"},
   [](double a, double b) { return a * b; },
   [](double a, double b, double, double o[2]) { o[0] = b; o[1] = a; },
   [](Interval a, Interval b) { return a * b; }},
  {"neg",    1, false, "-{a}",        {"-1", ""},
   [](double a, double) { return -a; },
   [](double, double, double, double o[2]) { o[0] = -1.0; o[1] = 0.0; },
   [](Interval a, Interval) { return -a; }},
  {"div",    2, false, "{a} / {b}",   {"1 / {b}", "-{r} / {b}"},
   [](double a, double b) { return a / b; },
   [](double, double b, double r, double o[2]) { o[0] = 1.0 / b; o[1] = -r / b; },
   [](Interval a, Interval b) { return a / b; }},
  {"square", 1, false, "square({a})",    {"2 * {a}", ""},
   [](double a, double) { return a * a; },
   [](double a, double, double, double o[2]) { o[0] = 2.0 * a; o[1] = 0.0; },
   [](Interval a, Interval) { return square(a); }},
  {"sin",    1, false, "sin({a})",    {"cos({a})", ""},
   [](double a, double) { return std::sin(a); },
   [](double a, double, double, double o[2]) { o[0] = std::cos(a); o[1] = 0.0; },
   [](Interval a, Interval) { return sin(a); }},
  {"cos",    1, false, "cos({a})",    {"-sin({a})", ""},
   [](double a, double) { return std::cos(a); },
   [](double a, double, double, double o[2]) { o[0] = -std::sin(a); o[1] = 0.0; },
   [](Interval a, Interval) { return cos(a); }},
};
// clang-format on

inline const OpInfo& info(Op op) { return kOps[static_cast<int>(op)]; }

}  // namespace safemotion::codegen
