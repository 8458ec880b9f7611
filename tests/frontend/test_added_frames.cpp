// Frames added to a URDF (frontend/added_frames.hpp): a chain whose root or tip is a frame is the
// chain of the same URDF with that link written in by hand (same canonical model text, so the
// same hash and the same kernels, and the same outputs from the instruction list); a frame moves
// the hash only when it moves the chain; the loaded URDF is left as it was; and every bad frame
// is a UserError naming the file, the frame's key and what was wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "codegen/chain_report.hpp"
#include "codegen/model_hash.hpp"
#include "codegen/pipeline.hpp"
#include "frontend/added_frames.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/errors.hpp"
#include "tests/user_error.hpp"

namespace safemotion {
namespace {

const std::string kArm = std::string(SAFEMOTION_SOURCE_DIR) + "/models/test/arm3d.urdf";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string text17(const std::array<double, 3>& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", v[0], v[1], v[2]);
  return buf;
}

/// The URDF text with FRAMES written in by hand, as a user without frames would edit it.
std::string edited_by_hand(std::string xml, const std::vector<FrameSpec>& frames) {
  std::string links;
  for (const FrameSpec& f : frames)
    links += "  <link name=\"" + f.name + "\"/>\n  <joint name=\"" + frame_joint_name(f.name) +
             "\" type=\"fixed\">\n    <parent link=\"" + f.parent + "\"/>\n    <child link=\"" +
             f.name + "\"/>\n    <origin xyz=\"" + text17(f.xyz) + "\" rpy=\"" + text17(f.rpy) +
             "\"/>\n  </joint>\n";
  xml.insert(xml.rfind("</robot>"), links);
  return xml;
}

ChainOptions options(const std::string& root, const std::string& tip,
                     std::vector<FrameSpec> frames) {
  ChainOptions o;
  o.root = root;
  o.tip = tip;
  o.frames = std::move(frames);
  return o;
}

using safemotion::test_support::user_error;

struct FrameCase {
  const char* name;
  const char* root;
  const char* tip;
  std::vector<FrameSpec> frames;
};

// Root and tip frames, on the URDF's root and deep in the tree, one hanging from another (and
// given before it), with general rotations, so placements, reversals and lumping are exercised.
const FrameCase kCases[] = {
    {"root_frame", "mount", "tool", {{"mount", "base_link", {0.1, -0.05, 0.02}, {0.3, -0.2, 0.7}}}},
    {"tip_frame",
     "base_link",
     "tool_tip",
     {{"tool_tip", "link5", {0.09, 0.01, 0.03}, {0, 0.4, 0}}}},
    {"root_mid_chain_and_tip",
     "clamp",
     "tcp",
     {{"tcp", "tool", {0, 0, 0.05}, {0, 0, 0}},
      {"clamp", "clamp_base", {0.02, 0, 0}, {-0.5, 0.1, 0.2}},
      {"clamp_base", "link2", {0.0, 0.03, 0.01}, {0.2, 0, 0}}}},
};

class FrameEqualsHandEdit : public ::testing::TestWithParam<FrameCase> {};

TEST_P(FrameEqualsHandEdit, SameCanonicalModelHashAndOutputs) {
  const FrameCase& c = GetParam();
  const Model framed = build_chain(load_urdf(kArm), options(c.root, c.tip, c.frames));
  const Model edited = build_chain(load_urdf_string(edited_by_hand(slurp(kArm), c.frames), kArm),
                                   options(c.root, c.tip, {}));
  EXPECT_EQ(codegen::canonical_model_text(framed), codegen::canonical_model_text(edited));
  EXPECT_EQ(codegen::model_hash(framed), codegen::model_hash(edited));
  EXPECT_EQ(framed.merged_fixed, edited.merged_fixed);
  ASSERT_EQ(framed.bodies.size(), edited.bodies.size());
  for (std::size_t b = 0; b < framed.bodies.size(); ++b)
    EXPECT_EQ(framed.bodies[b].links, edited.bodies[b].links) << "body " << b;

  const codegen::Compiled a = codegen::compile(framed), b = codegen::compile(edited);
  std::vector<double> q, qd, qdd;
  for (int i = 0; i < framed.nq(); ++i) {
    q.push_back(0.3 - 0.1 * i);
    qd.push_back(0.5 + 0.2 * i);
    qdd.push_back(-1.0 + 0.7 * i);
  }
  EXPECT_EQ(evaluation_json(framed, a.program, q, qd, qdd),
            evaluation_json(edited, b.program, q, qd, qdd));
}

INSTANTIATE_TEST_SUITE_P(Arm3d, FrameEqualsHandEdit, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<FrameCase>& info) {
                           return std::string(info.param.name);
                         });

// The hash is the chain's: moving a frame that is the root changes it, a frame the chain does
// not use (massless, off the chain) does not.
TEST(AddedFrames, HashFollowsTheChain) {
  const LoadedUrdf urdf = load_urdf(kArm);
  const FrameSpec mount{"mount", "base_link", {0.1, -0.05, 0.02}, {0.3, -0.2, 0.7}};
  FrameSpec moved = mount;
  moved.xyz[2] += 1e-3;
  const std::string at_mount =
      codegen::model_hash(build_chain(urdf, options("mount", "tool", {mount})));
  EXPECT_NE(at_mount, codegen::model_hash(build_chain(urdf, options("mount", "tool", {moved}))));
  EXPECT_EQ(codegen::model_hash(build_chain(urdf, options("base_link", "tool", {mount}))),
            codegen::model_hash(build_chain(urdf, options("base_link", "tool", {}))));
}

// One loaded URDF serves several chains: with_frames works on a copy.
TEST(AddedFrames, LoadedUrdfIsLeftAsItWas) {
  const LoadedUrdf urdf = load_urdf(kArm);
  const std::vector<FrameSpec> frames = {{"mount", "base_link", {0, 0, 0.01}, {0, 0, 0}}};
  const LoadedUrdf extended = with_frames(urdf, options("mount", "tool", frames));
  EXPECT_TRUE(extended.model->getLink("mount"));
  EXPECT_TRUE(extended.model->getJoint("frame:mount"));
  EXPECT_FALSE(urdf.model->getLink("mount"));
  EXPECT_EQ(urdf.model->getLink("base_link")->child_joints.size(), 1u);
  EXPECT_EQ(extended.model->getRoot()->name, "base_link");
  EXPECT_NO_THROW(build_chain(urdf, options("mount", "tool", frames)));
  EXPECT_NO_THROW(build_chain(urdf, options("mount", "tool", frames)));
  EXPECT_NO_THROW(build_chain(urdf, options("base_link", "tool", {})));
}

struct BadFrame {
  const char* name;
  std::vector<FrameSpec> frames;
  const char* element;  // as a problem file names it
  const char* detail;   // a part of the message
};

const BadFrame kBad[] = {
    {"unknown_parent",
     {{"sole", "link_5", {0, 0, 0}, {0, 0, 0}}},
     "frames.sole.parent",
     "got 'link_5'; hint: the nearest are link5"},
    {"unknown_parent_names_frames",
     {{"a", "base_link", {0, 0, 0}, {0, 0, 0}}, {"sole", "tcp", {0, 0, 0}, {0, 0, 0}}},
     "frames.sole.parent",
     "expected a link of robot 'arm3d' or another frame, got 'tcp'"},
    {"name_is_a_link",
     {{"tool", "link5", {0, 0, 0}, {0, 0, 0}}},
     "frames.tool",
     "expected a name that is not a link of robot 'arm3d', got 'tool' (a link of"},
    {"self_parent",
     {{"sole", "sole", {0, 0, 0}, {0, 0, 0}}},
     "frames.sole.parent",
     "(a cycle: sole -> sole)"},
    {"cycle",
     {{"a", "b", {0, 0, 0}, {0, 0, 0}},
      {"b", "c", {0, 0, 0}, {0, 0, 0}},
      {"c", "a", {0, 0, 0}, {0, 0, 0}}},
     "frames.a.parent",
     "(a cycle: a -> b -> c -> a); hint: attach one of these frames to a link"},
    {"given_twice",
     {{"sole", "link5", {0, 0, 0}, {0, 0, 0}}, {"sole", "link4", {0, 0, 0}, {0, 0, 0}}},
     "frames.sole",
     "expected a name no other frame has"},
    {"not_finite",
     {{"sole", "link5", {0, NAN, 0}, {0, 0, 0}}},
     "frames.sole.xyz",
     "expected three finite numbers"},
};

class BadFrames : public ::testing::TestWithParam<BadFrame> {};

TEST_P(BadFrames, UserErrorNamesFileAndKey) {
  const BadFrame& c = GetParam();
  ChainOptions o = options("base_link", "tool", c.frames);
  o.frames_file = "step.yaml";
  o.frames_key = "frames";
  const std::string message = user_error([&] { build_chain(load_urdf(kArm), o); });
  EXPECT_EQ(message.rfind(std::string("step.yaml: ") + c.element + ": expected ", 0), 0u)
      << message;
  EXPECT_NE(message.find(c.detail), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Arm3d, BadFrames, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<BadFrame>& info) {
                           return std::string(info.param.name);
                         });

// From the command line, the URDF and the flag: "arm3d.urdf: --frame sole: ...".
TEST(AddedFrames, CommandLineMessagesNameTheFlag) {
  const std::string message = user_error([] {
    build_chain(load_urdf(kArm), options("sole", "tool", {{"sole", "bas_link", {0, 0, 0}, {}}}));
  });
  EXPECT_EQ(message.rfind(kArm + ": --frame sole: expected a link", 0), 0u) << message;
  EXPECT_NE(message.find("base_link"), std::string::npos) << message;
}

// A root or tip that names no link, when frames are given, suggests the frames too.
TEST(AddedFrames, UnknownRootSuggestsFrames) {
  const std::string message = user_error([] {
    build_chain(load_urdf(kArm), options("mont", "tool", {{"mount", "base_link", {}, {}}}));
  });
  EXPECT_NE(message.find("the nearest links are mount"), std::string::npos) << message;
}

}  // namespace
}  // namespace safemotion
