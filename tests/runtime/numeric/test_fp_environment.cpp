// runtime/numeric/fp_environment.hpp: the default environment is sound, and each way of breaking it
// (directed rounding through fesetround, through MXCSR alone, flush-to-zero, denormals-are-zero)
// is named in the error. Every test restores the environment however it ends.
#include <gtest/gtest.h>

#include <cfenv>
#include <string>

#include "runtime/numeric/fp_environment.hpp"
#include "tests/runtime/numeric/fp_state_guard.hpp"

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace safemotion {
namespace {

using safemotion::testing::FpStateGuard;

/// require_sound_fp_environment("test") throws an FpEnvironmentError (a UserError) whose
/// message names the caller and contains PROBLEM.
void expect_refused(const std::string& problem) {
  try {
    require_sound_fp_environment("test");
    ADD_FAILURE() << "accepted an environment with: " << problem;
  } catch (const FpEnvironmentError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("test: the floating-point environment", 0), 0u) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
    EXPECT_NE(what.find("hint: "), std::string::npos) << what;
  }
}

TEST(FpEnvironment, DefaultIsSound) {
  EXPECT_EQ(fp_environment_problems(), "");
  EXPECT_NO_THROW(require_sound_fp_environment("test"));
}

TEST(FpEnvironment, RefusesDirectedRounding) {
  for (const auto& [mode, name] : {std::pair<int, const char*>{FE_UPWARD, "upward"},
                                   {FE_DOWNWARD, "downward"},
                                   {FE_TOWARDZERO, "toward zero"}}) {
    const FpStateGuard guard;
    ASSERT_EQ(std::fesetround(mode), 0);
    expect_refused(std::string("rounding mode is ") + name + " (fegetround)");
  }
  EXPECT_EQ(fp_environment_problems(), "");
}

#if defined(__x86_64__)
TEST(FpEnvironment, RefusesSseRoundingThatFegetroundDoesNotSee) {
  const FpStateGuard guard;
  _MM_SET_ROUNDING_MODE(_MM_ROUND_DOWN);  // MXCSR only; glibc's fegetround reads the x87 word
  expect_refused("SSE rounding mode is downward (MXCSR rounding control)");
}

TEST(FpEnvironment, RefusesFlushToZero) {
  const FpStateGuard guard;
  _mm_setcsr(_mm_getcsr() | 0x8000u);
  expect_refused("flush-to-zero is on (MXCSR FTZ)");
}

TEST(FpEnvironment, RefusesDenormalsAreZero) {
  const FpStateGuard guard;
  _mm_setcsr(_mm_getcsr() | 0x0040u);
  expect_refused("denormals-are-zero is on (MXCSR DAZ)");
}

TEST(FpEnvironment, NamesEveryProblem) {
  const FpStateGuard guard;
  _mm_setcsr(_mm_getcsr() | 0x8040u);
  ASSERT_EQ(std::fesetround(FE_UPWARD), 0);
  EXPECT_EQ(fp_environment_problems(),
            "rounding mode is upward (fegetround); SSE rounding mode is upward (MXCSR rounding "
            "control); flush-to-zero is on (MXCSR FTZ); denormals-are-zero is on (MXCSR DAZ)");
}
#endif

}  // namespace
}  // namespace safemotion
