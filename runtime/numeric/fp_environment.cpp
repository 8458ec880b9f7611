#include "runtime/numeric/fp_environment.hpp"

#include <cfenv>

#if defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#define SAFEMOTION_HAVE_MXCSR 1
#else
#define SAFEMOTION_HAVE_MXCSR 0
#endif

namespace safemotion {
namespace {

const char* rounding_name(int mode) {
  switch (mode) {
    case FE_TONEAREST:
      return "to nearest";
    case FE_UPWARD:
      return "upward";
    case FE_DOWNWARD:
      return "downward";
    case FE_TOWARDZERO:
      return "toward zero";
    default:
      return "unknown";
  }
}

void add(std::string& list, const std::string& problem) {
  if (!list.empty()) list += "; ";
  list += problem;
}

}  // namespace

std::string fp_environment_problems() {
  std::string problems;
  const int mode = std::fegetround();
  if (mode != FE_TONEAREST)
    add(problems, std::string("rounding mode is ") + rounding_name(mode) + " (fegetround)");
#if SAFEMOTION_HAVE_MXCSR
  // MXCSR bits: 6 DAZ, 13-14 rounding control (0: to nearest), 15 FTZ (Intel SDM vol. 1, 10.2.3).
  constexpr unsigned kDaz = 0x0040, kRounding = 0x6000, kFtz = 0x8000;
  const unsigned csr = _mm_getcsr();
  if ((csr & kRounding) != 0) {
    static const char* const kModes[4] = {"to nearest", "downward", "upward", "toward zero"};
    add(problems, std::string("SSE rounding mode is ") + kModes[(csr & kRounding) >> 13] +
                      " (MXCSR rounding control)");
  }
  if ((csr & kFtz) != 0) add(problems, "flush-to-zero is on (MXCSR FTZ)");
  if ((csr & kDaz) != 0) add(problems, "denormals-are-zero is on (MXCSR DAZ)");
#endif
  return problems;
}

void require_sound_fp_environment(const char* where) {
  const std::string problems = fp_environment_problems();
  if (problems.empty()) return;
  throw FpEnvironmentError(
      std::string(where) +
      ": the floating-point environment cannot support sound interval bounds: expected rounding "
      "to nearest with subnormal numbers kept (no FTZ, no DAZ), got: " +
      problems +
      "; hint: a library built with -ffast-math or -Ofast sets FTZ and DAZ when loaded "
      "(crtfastmath.o), or a call to fesetround or _mm_setcsr changed the mode; restore it "
      "before bounding");
}

}  // namespace safemotion
