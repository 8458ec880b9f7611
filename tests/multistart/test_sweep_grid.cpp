// The grid of safeplan sweep: ranges give the decimals a person would write, lists are taken as
// given, the first --set varies slowest, a --with is zipped with its --set, and malformed flags
// are user errors naming them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "runtime/multistart/sweep_grid.hpp"
#include "tests/user_error.hpp"

namespace safemotion::multistart {
namespace {

using safemotion::test_support::user_error;
using Values = std::vector<std::string>;

TEST(SweepGrid, RangesCountInTheirOwnDecimals) {
  const SweepAxis x = parse_sweep_axis("boundary.end.x=0.02:0.10:0.01");
  EXPECT_EQ(x.key, "boundary.end.x");
  EXPECT_EQ(x.flag, "--set boundary.end.x=0.02:0.10:0.01");
  EXPECT_EQ(x.values, (Values{"0.02", "0.03", "0.04", "0.05", "0.06", "0.07", "0.08", "0.09",
                              "0.10"}));  // 0.1 reached although 0.02 + 8 * 0.01 < 0.1
  EXPECT_EQ(parse_sweep_axis("k=1:2:0.5").values, (Values{"1.0", "1.5", "2.0"}));
  EXPECT_EQ(parse_sweep_axis("k=0:1:0.4").values, (Values{"0.0", "0.4", "0.8"}));  // not 1
  EXPECT_EQ(parse_sweep_axis("k=-0.02:-0.04:-0.01").values, (Values{"-0.02", "-0.03", "-0.04"}));
  EXPECT_EQ(parse_sweep_axis("k=1e-3:3e-3:1e-3").values, (Values{"0.001", "0.002", "0.003"}));
  EXPECT_EQ(parse_sweep_axis("k=3:3:1").values, (Values{"3"}));
  EXPECT_EQ(parse_sweep_axis("cost=time,energy").values, (Values{"time", "energy"}));
  EXPECT_EQ(parse_sweep_axis("k=0.5").values, (Values{"0.5"}));
}

TEST(SweepGrid, TheFirstSetVariesSlowestAndAWithGoesWithItsSet) {
  const std::vector<SweepAxis> axes = {parse_sweep_axis("a=1,2"), parse_sweep_axis("b=x,y,z"),
                                       parse_sweep_axis("c=-1,-2,-3", true)};
  ASSERT_EQ(grid_size(axes), 6u);
  EXPECT_EQ(grid_point(axes, 0), (Values{"1", "x", "-1"}));
  EXPECT_EQ(grid_point(axes, 1), (Values{"1", "y", "-2"}));
  EXPECT_EQ(grid_point(axes, 2), (Values{"1", "z", "-3"}));
  EXPECT_EQ(grid_point(axes, 3), (Values{"2", "x", "-1"}));
  EXPECT_EQ(grid_point(axes, 5), (Values{"2", "z", "-3"}));
}

TEST(SweepGrid, MalformedFlagsAreNamed) {
  auto error = [](const std::string& text, bool with = false) {
    return user_error([&] { grid_size({parse_sweep_axis(text, with)}); });
  };
  EXPECT_NE(error("boundary.end.x").find("--set boundary.end.x: expected KEY=FROM:TO:STEP"),
            std::string::npos);
  EXPECT_NE(error("=1:2:1").find("expected KEY="), std::string::npos);
  EXPECT_NE(error("k=1:2").find("expected KEY=FROM:TO:STEP"), std::string::npos);
  EXPECT_NE(error("k=1:x:1").find("expected TO as a number, got 'x'"), std::string::npos);
  EXPECT_NE(error("k=1:2:0").find("STEP other than 0"), std::string::npos);
  EXPECT_NE(error("k=2:1:0.5").find("FROM <= TO for STEP > 0"), std::string::npos);
  EXPECT_NE(error("k=1:2:-1").find("FROM >= TO for STEP < 0"), std::string::npos);
  EXPECT_NE(error("k=0:1:1e-9").find("at most 1000000 values"), std::string::npos);
  EXPECT_NE(error("k=a,,b").find("an empty value"), std::string::npos);
  EXPECT_NE(error("seed=1:5:1").find("give --seed"), std::string::npos);
  EXPECT_NE(error("k=1", true).find("--with k=1: expected a --set before it"), std::string::npos);
  EXPECT_NE(user_error([] {
              grid_size({parse_sweep_axis("a=1,2"), parse_sweep_axis("b=1,2,3", true)});
            }).find("--with b=1,2,3: expected 2 values, as --set a=1,2, got 3"),
            std::string::npos);
  EXPECT_NE(user_error([] {
              grid_size({parse_sweep_axis("a=1,2"), parse_sweep_axis("a=3")});
            }).find("--set a=3: expected each key in one --set or --with"),
            std::string::npos);
  EXPECT_NE(user_error([] {
              grid_size({parse_sweep_axis("a=0:999:1"), parse_sweep_axis("b=0:999:1"),
                         parse_sweep_axis("c=0:1:1")});
            }).find("a grid of at most 1000000 points"),
            std::string::npos);
}

}  // namespace
}  // namespace safemotion::multistart
