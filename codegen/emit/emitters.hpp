// The back-ends. Each walks the same instruction list and returns one file's text; none keeps
// state between calls, so emitting twice gives the same bytes.
#pragma once

#include <string>

#include "codegen/emit/kernel_source.hpp"

namespace safemotion::codegen {

/// NAME.h: sizes and the extern "C" entry points of every kernel.
std::string emit_header(const KernelSource& k);

/// NAME_values.cpp: void NAME_values(const double* in, double* out), and NAME_model_hash() and
/// NAME_model_text(), the hash and the canonical text of the model the kernels were made from.
std::string emit_double_kernel(const KernelSource& k);

/// NAME_jacobian.cpp: void NAME_jacobian(const double* in, double* out, double* jacobian), the
/// values and the dense row-major Jacobian (outputs x inputs) by forward mode over the
/// structurally non-zero partials only.
std::string emit_derivative_kernel(const KernelSource& k);

/// NAME_interval.cpp: void NAME_interval(const Interval* in, Interval* out), the natural
/// inclusion of every output over a box of inputs.
std::string emit_interval_kernel(const KernelSource& k);

/// Taylor kernels are emitted for every order from 1 to this.
inline constexpr int kTaylorMaxOrder = 4;

/// NAME_taylor.cpp: void NAME_taylorK(const Interval* in, Interval* out) for K = 1..4: the
/// truncated Taylor series (coefficients 0..K, interval) of every output, from the series of
/// the inputs; in[i * (K + 1) + j] is coefficient j of input i, and likewise out.
std::string emit_taylor_kernel(const KernelSource& k);

}  // namespace safemotion::codegen
