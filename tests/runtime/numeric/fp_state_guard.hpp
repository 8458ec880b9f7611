// For the tests that change the floating-point environment on purpose: restores the rounding
// mode (and, on x86-64, the whole MXCSR: FTZ, DAZ, its own rounding bits) however the test ends.
#pragma once

#include <cfenv>

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace safemotion::testing {

struct FpStateGuard {
  int rounding = std::fegetround();
#if defined(__x86_64__)
  unsigned csr = _mm_getcsr();
#endif
  ~FpStateGuard() {
#if defined(__x86_64__)
    _mm_setcsr(csr);
#endif
    std::fesetround(rounding);
  }
};

}  // namespace safemotion::testing
