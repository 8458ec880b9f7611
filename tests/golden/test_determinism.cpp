// Determinism of safegen's output (docs/DESIGN.md, section 7): the same model generates the same
// bytes every time, a URDF whose <link> and <joint> elements come in another order generates the
// same bytes and hashes the same, and different models hash differently.
#include <gtest/gtest.h>
#include <tinyxml.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "codegen/generate.hpp"
#include "codegen/model_hash.hpp"
#include "codegen/pipeline.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/urdf_loader.hpp"

namespace safemotion {
namespace {

struct Case {
  std::string name;  // kernel name, also the test name
  std::string urdf;  // relative to the source directory
  std::string root, tip;
  bool sagittal = false;
  std::vector<std::pair<std::string, double>> locks;
};

// Parameterised test names already say which case runs; print it the same way.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

std::string source_path(const std::string& relative) {
  return std::string(SAFEMOTION_SOURCE_DIR) + "/" + relative;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ChainOptions options_of(const Case& c) {
  ChainOptions o;
  o.root = c.root;
  o.tip = c.tip;
  o.sagittal = c.sagittal;
  o.locks = c.locks;
  return o;
}

/// The command line the banner carries; fixed per case, so only the model can change the bytes.
std::string command_of(const Case& c) {
  return "safegen generate " + c.urdf + " --root " + c.root + " --tip " + c.tip +
         (c.sagittal ? " --plane sagittal" : "") + " --name " + c.name + " -o DIR";
}

Model model_from_text(const Case& c, const std::string& xml) {
  return build_chain(load_urdf_string(xml, source_path(c.urdf)), options_of(c));
}

Model model_from_file(const Case& c) {
  return build_chain(load_urdf(source_path(c.urdf)), options_of(c));
}

std::vector<codegen::GeneratedFile> generate(const Case& c, const Model& model) {
  const codegen::Compiled compiled = codegen::compile(model);
  return codegen::generate_kernels(model, compiled, c.name, command_of(c));
}

/// The URDF with the <link> and <joint> children of <robot> in reverse order (everything else,
/// materials and comments, stays where it was). Empty when the text is not a URDF.
std::string reorder_links_and_joints(const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return "";
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return "";
  std::vector<TiXmlNode*> moved;
  for (TiXmlElement* e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Value();
    if (tag == "link" || tag == "joint") moved.push_back(e);
  }
  std::vector<TiXmlNode*> clones;
  for (TiXmlNode* e : moved) {
    clones.push_back(e->Clone());
    robot->RemoveChild(e);
  }
  for (auto it = clones.rbegin(); it != clones.rend(); ++it) robot->LinkEndChild(*it);
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

/// The names of the <link> and <joint> children of <robot>, in document order.
std::vector<std::string> element_order(const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  std::vector<std::string> names;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return names;
  for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    const std::string tag = e->Value();
    const char* name = e->Attribute("name");
    if (tag == "link" || tag == "joint") names.push_back(tag + " " + (name ? name : "?"));
  }
  return names;
}

/// Empty when A and B are equal, else where they first differ: line number and both lines.
std::string first_difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ha = static_cast<bool>(std::getline(sa, la));
    const bool hb = static_cast<bool>(std::getline(sb, lb));
    if (!ha && !hb) return "the texts differ only in the final newline";
    if (ha && hb && la == lb) continue;
    return "first difference at line " + std::to_string(line) +
           ":\n  first:  " + (ha ? la : "<end of text>") +
           "\n  second: " + (hb ? lb : "<end of text>");
  }
}

void expect_same_files(const std::vector<codegen::GeneratedFile>& first,
                       const std::vector<codegen::GeneratedFile>& second) {
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].name, second[i].name);
    EXPECT_EQ(first_difference(first[i].text, second[i].text), "") << "in " << first[i].name;
  }
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"hoap3_sagittal", "models/hoap3/hoap3.urdf", "l_sole", "r_sole", true, {}},
      {"hoap3_legs", "models/hoap3/hoap3.urdf", "l_sole", "r_sole", false, {}},
      {"arm3d", "models/test/arm3d.urdf", "base_link", "tool", false, {}},
      {"pendulum2", "models/test/pendulum2.urdf", "base", "tip", false, {}},
  };
  return all;
}

class Determinism : public ::testing::TestWithParam<Case> {};

TEST_P(Determinism, GeneratingTwiceGivesIdenticalFiles) {
  const Case& c = GetParam();
  const Model first_model = model_from_file(c);
  const auto first = generate(c, first_model);
  const Model second_model = model_from_file(c);
  const auto second = generate(c, second_model);
  ASSERT_GE(first.size(), 5u);  // NAME.h, the kernels and manifest.json
  expect_same_files(first, second);
  // The same compiled program emitted twice gives the same text too (emitter counters are local).
  const codegen::Compiled compiled = codegen::compile(first_model);
  expect_same_files(codegen::generate_kernels(first_model, compiled, c.name, command_of(c)),
                    codegen::generate_kernels(first_model, compiled, c.name, command_of(c)));
}

TEST_P(Determinism, ReorderedUrdfGivesIdenticalFilesAndHash) {
  const Case& c = GetParam();
  const std::string original = read_text(source_path(c.urdf));
  const std::string reordered = reorder_links_and_joints(original);
  ASSERT_FALSE(reordered.empty()) << source_path(c.urdf) << " is not a URDF TinyXML can read";
  const std::vector<std::string> order = element_order(original);
  const std::vector<std::string> new_order = element_order(reordered);
  ASSERT_GT(order.size(), 2u);
  ASSERT_EQ(std::vector<std::string>(order.rbegin(), order.rend()), new_order)
      << "the reordering did not reverse the elements";

  const Model from_file = model_from_file(c);
  const Model from_reordered = model_from_text(c, reordered);
  EXPECT_EQ(codegen::model_hash(from_file), codegen::model_hash(from_reordered))
      << "canonical model text: "
      << first_difference(codegen::canonical_model_text(from_file),
                          codegen::canonical_model_text(from_reordered));
  expect_same_files(generate(c, from_file), generate(c, from_reordered));
}

INSTANTIATE_TEST_SUITE_P(Models, Determinism, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

/// A copy of TEXT with the first occurrence of FROM replaced by TO (which must occur).
std::string replace_once(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

TEST(ModelHash, DifferentModelsHashDifferently) {
  std::vector<std::pair<std::string, std::string>> hashes;  // (what, hash)
  for (const Case& c : cases())
    hashes.emplace_back(c.name, codegen::model_hash(model_from_file(c)));

  // One number changed in the URDF: a mass (every kernel depends on it).
  const Case pendulum = cases().back();
  const std::string text = read_text(source_path(pendulum.urdf));
  hashes.emplace_back(
      "pendulum2 with the upper mass changed",
      codegen::model_hash(model_from_text(
          pendulum, replace_once(text, "<mass value=\"1\"/>", "<mass value=\"1.0000001\"/>"))));
  // The same URDF and chain with one joint locked, at two different values.
  Case locked = cases()[1];
  locked.locks = {{"l_hip_yaw", 0.1}};
  hashes.emplace_back("hoap3_legs, l_hip_yaw locked at 0.1",
                      codegen::model_hash(model_from_file(locked)));
  locked.locks = {{"l_hip_yaw", 0.2}};
  hashes.emplace_back("hoap3_legs, l_hip_yaw locked at 0.2",
                      codegen::model_hash(model_from_file(locked)));
  // The chain walked the other way.
  Case reversed = cases()[1];
  std::swap(reversed.root, reversed.tip);
  hashes.emplace_back("hoap3_legs from r_sole to l_sole",
                      codegen::model_hash(model_from_file(reversed)));

  for (size_t i = 0; i < hashes.size(); ++i) {
    EXPECT_EQ(hashes[i].second.size(), 64u) << hashes[i].first;
    for (size_t j = i + 1; j < hashes.size(); ++j)
      EXPECT_NE(hashes[i].second, hashes[j].second)
          << hashes[i].first << " and " << hashes[j].first << " hash the same";
  }
}

// Names come from the URDF and may hold anything, newlines included: written unquoted, a name
// could pass for the fields after it, and two different models would share their canonical text
// (and so their hash, and the kernels matched by both).
TEST(ModelHash, NamesCannotPassForOtherFields) {
  const Model base = model_from_file(cases()[1]);
  Model two_locks = base, one_lock = base;
  two_locks.locked = {{"a", 0.1, false, "--lock"}, {"b", 0.2, false, "--lock"}};
  one_lock.locked = {{"a 0x1.999999999999ap-4\nlocked b", 0.2, false, "--lock"}};
  Model split_robot = base, split_root = base;
  split_robot.robot_name = "r\nroot x";
  split_robot.options.root = "y";
  split_root.robot_name = "r";
  split_root.options.root = "x\nroot y";
  Model quote = base;
  quote.joints[0].name = "x\" revolute";
  for (const auto& [first, second] :
       {std::pair(&two_locks, &one_lock), std::pair(&split_robot, &split_root)}) {
    EXPECT_NE(codegen::canonical_model_text(*first), codegen::canonical_model_text(*second));
    EXPECT_NE(codegen::model_hash(*first), codegen::model_hash(*second));
  }
  const std::string text = codegen::canonical_model_text(quote);
  EXPECT_NE(text.find("joint \"x\\x22 revolute\" "), std::string::npos) << text;
}

TEST(ModelHash, ShippedManifestsCarryTheHashOfTheirModel) {
  for (const Case& c : cases()) {
    if (c.name != "hoap3_sagittal" && c.name != "hoap3_legs") continue;
    const std::string manifest = read_text(source_path("generated/" + c.name + "/manifest.json"));
    const std::string hash = codegen::model_hash(model_from_file(c));
    EXPECT_NE(manifest.find("\"input_hash\": \"" + hash + "\""), std::string::npos)
        << "generated/" << c.name << "/manifest.json does not carry the hash " << hash;
  }
}

}  // namespace
}  // namespace safemotion
