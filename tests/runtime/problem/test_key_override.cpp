// Keys set before a problem document is parsed (safeplan sweep --set): the dotted path reaches
// mappings and lists, adds what is missing, gives the value the type it would have in the file,
// and a path that cannot be followed is a UserError naming the flag.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "runtime/problem/key_override.hpp"
#include "runtime/problem/problem_file.hpp"
#include "tests/user_error.hpp"

namespace safemotion {
namespace {

using safemotion::test_support::user_error;

const std::string kHoap3Dir = std::string(SAFEMOTION_SOURCE_DIR) + "/models/hoap3";
const char* const kText =
    "model: {urdf: hoap3.urdf, root: l_sole, tip: r_sole}\n"
    "boundary: {start: {x: -0.05}, end: {x: 0.05}}\n"
    "duration: [0.5, 3]\n";

Problem with(const std::string& key, const std::string& value) {
  YAML::Node doc = YAML::Load(kText);
  apply_key_override(doc, {key, value, "--set " + key + "=" + value});
  return parse_problem(doc, "inline.yaml", kHoap3Dir);
}

TEST(KeyOverride, SetsMappingKeysListItemsAndMissingKeys) {
  EXPECT_EQ(*with("boundary.end.x", "0.07").end.x, 0.07);
  EXPECT_EQ(*with("boundary.end.x", "0.07").start.x, -0.05);
  EXPECT_EQ(with("duration.1", "2.5").duration, std::make_pair(0.5, 2.5));
  EXPECT_EQ(*with("boundary.end.z", "0.01").end.z, 0.01);  // not in the file
  EXPECT_EQ(with("solver.max_iterations", "7").solver.max_iterations, 7);
  EXPECT_EQ(with("cost", "energy").cost, CostKind::Energy);
}

TEST(KeyOverride, LeavesTheOriginalToAClone) {
  const YAML::Node doc = YAML::Load(kText);
  YAML::Node copy = YAML::Clone(doc);
  apply_key_override(copy, {"boundary.end.x", "0.09", "--set"});
  EXPECT_EQ(doc["boundary"]["end"]["x"].as<double>(), 0.05);
  EXPECT_EQ(copy["boundary"]["end"]["x"].as<double>(), 0.09);
}

TEST(KeyOverride, APathThatCannotBeFollowedNamesTheFlag) {
  EXPECT_NE(user_error([] {
              with("boundary.end.x.y", "1");
            }).find("--set boundary.end.x.y=1: expected a mapping or a list at boundary.end.x"),
            std::string::npos);
  EXPECT_NE(user_error([] {
              with("duration.2", "1");
            }).find("expected an index from 0 to 1 after duration, got '2'"),
            std::string::npos);
  EXPECT_NE(user_error([] { with("duration.x", "1"); }).find("got 'x'"), std::string::npos);
  EXPECT_NE(user_error([] { with("boundary..x", "1"); }).find("no empty name"), std::string::npos);
  EXPECT_NE(user_error([] { with("cost", "[1, 2"); }).find("a YAML value"), std::string::npos);
  // The parser judges the key and the value, as if they were in the file.
  EXPECT_NE(user_error([] { with("boundary.end.xx", "1"); }).find("did you mean x?"),
            std::string::npos);
  EXPECT_NE(user_error([] { with("duration.0", "'1'"); }).find("duration"), std::string::npos);
}

}  // namespace
}  // namespace safemotion
