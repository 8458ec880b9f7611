// NAME_model_text() (codegen/emit/double_emitter.cpp): compiled, the emitted literals give back
// the canonical model text byte for byte, even for a robot name that needs every escape and
// makes the text longer than one string literal may portably be.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "codegen/emit/kernel_source.hpp"
#include "codegen/model_hash.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/urdf_loader.hpp"
#include "odd_name.h"
#include "pendulum2.h"

namespace safemotion {
namespace {

Model pendulum(const std::string& urdf) {
  ChainOptions options;
  options.root = "base";
  options.tip = "tip";
  return build_chain(load_urdf(urdf), options);
}

TEST(ModelText, IsTheCanonicalTextOfTheModel) {
  const Model model = pendulum(std::string(SAFEMOTION_SOURCE_DIR) + "/models/test/pendulum2.urdf");
  EXPECT_EQ(pendulum2_model_text(), codegen::canonical_model_text(model));
  EXPECT_EQ(pendulum2_model_hash(), codegen::model_hash(model));
}

TEST(ModelText, SurvivesEveryEscapeAndAnyLength) {
  const Model model = pendulum(ODD_NAME_URDF);
  for (const char* c : {"\"", "\\", "?\?=", "\xc3\xa9"})
    ASSERT_NE(model.robot_name.find(c), std::string::npos) << "the robot name lost " << c;
  const std::string text = codegen::canonical_model_text(model);
  ASSERT_GT(text.size(), 65536u);
  EXPECT_EQ(odd_name_model_text(), text);
  EXPECT_EQ(odd_name_model_hash(), codegen::hash_text(text));
}

TEST(ModelText, EveryLiteralStaysShort) {
  const std::string text = std::string(100000, 'x') + "\n\"\\?\t\xff" + std::string(300, ' ');
  std::istringstream lines(codegen::string_literal_lines(text, "  "));
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    // The indent, the quotes and the comma around at most kLiteralPieceBytes bytes of text, each
    // at most 4 characters escaped.
    EXPECT_LE(line.size(), 2 + 2 + 1 + 4 * codegen::kLiteralPieceBytes) << line;
  }
  EXPECT_GE(count, static_cast<int>(text.size() / codegen::kLiteralPieceBytes));
}

}  // namespace
}  // namespace safemotion
