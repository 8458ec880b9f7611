// The floating-point environment the interval bounds rely on (design.md, section 5): rounding to
// nearest, and subnormal numbers neither flushed to zero nor read as zero.
//
// Why each matters, although the interval operations step every bound outward from whatever the
// hardware returns:
//  - Flush-to-zero (FTZ) replaces a subnormal result by 0, and the operations keep a sum or
//    product that comes out as 0 unstepped because, with gradual underflow, such a result is exact
//    (runtime/numeric/interval.hpp, sum_down and product_down). Flushed, it is not.
//  - Denormals-are-zero (DAZ) reads a subnormal operand as 0, so a bound like 2^-1074 times 1e300
//    gives 0 instead of about 5e-24, and stepping 0 outward no longer covers the real product.
//  - Rounding other than to nearest: libm's sin and cos are documented to 1 ulp (the margin the
//    interval versions widen by) in round-to-nearest only, and the double kernels, the dense check
//    and the comparison of point values with enclosures assume it.
// None of these is a bug in safemotion: something in the process set them (a shared library
// built with -ffast-math links crtfastmath.o, which sets FTZ and DAZ at start-up; a call to
// fesetround or _mm_setcsr), so the error is a UserError.
#pragma once

#include <string>

#include "frontend/errors.hpp"

namespace safemotion {

class FpEnvironmentError : public UserError {
 public:
  using UserError::UserError;
};

/// What is wrong with the current thread's floating-point environment, "; "-separated; empty when
/// it is sound. Checks fegetround() (on glibc x86-64 the x87 control word) and, on x86-64, the
/// SSE control register MXCSR, which the double arithmetic actually uses: its rounding field and
/// its FTZ and DAZ bits. Elsewhere only fegetround() is checked.
std::string fp_environment_problems();

/// Throws FpEnvironmentError naming WHERE (e.g. "certify") and every problem, with a hint.
void require_sound_fp_environment(const char* where);

}  // namespace safemotion
