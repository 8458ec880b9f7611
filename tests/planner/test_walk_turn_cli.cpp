// A turning walk whose pair of steps is not solved (three iterations per solve, no restart):
// `safeplan plan` tries the pair of half the turn, says so, exits 1 and writes nothing. (The
// continuation that succeeds, a 0.2 rad turn from the 0.1 rad pair, takes over a minute:
// docs/WALK.md measures it.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "safeplan_runner.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kSource = SAFEMOTION_SOURCE_DIR;

TEST(WalkTurnCli, AnUnsolvedPairIsTriedFromHalfTheTurnAndSaysSo) {
  const fs::path dir =
      fs::temp_directory_path() / ("safemotion_walk_turn_cli_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = safemotion::testing::slurp(kSource + "/models/hoap3/walk_turn.yaml");
  text = std::regex_replace(text, std::regex("urdf: hoap3.urdf"),
                            "urdf: " + kSource + "/models/hoap3/hoap3.urdf");
  text = std::regex_replace(text, std::regex("max_iterations: 1500"),
                            "max_iterations: 3\n  restarts: 0");
  std::ofstream(dir / "turn.yaml") << text;
  const safemotion::testing::CommandRun r = safemotion::testing::run_safeplan(
      SAFEPLAN_EXECUTABLE,
      "plan " + (dir / "turn.yaml").string() + " -o " + (dir / "walk.json").string(), dir);
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("the pair of half the turn (0.05 rad) was not solved either"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "walk.json"));
  fs::remove_all(dir);
}

}  // namespace
