// URDF text -> validated model -> chain -> what safegen info, eval and generate make of it.
//
// Input: 8 choice bytes, then the URDF text. The choices pick the root and the tip among the
// URDF's links (sorted by name), up to three locks among its moving joints and their values,
// --plane sagittal, --allow-out-of-range-locks, an added frame and an accepted inertia, so that
// one URDF reaches many chains. Chains of at most two joints are compiled, interpreted and
// emitted as well (what safegen eval and generate do; larger ones cost too much per input).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "codegen/chain_report.hpp"
#include "codegen/generate.hpp"
#include "codegen/model_hash.hpp"
#include "frontend/chain_builder.hpp"
#include "frontend/urdf_loader.hpp"
#include "tests/fuzz/harness.hpp"

namespace safemotion::fuzz {
namespace {

constexpr const char* kName = "fuzz_urdf_chain";
constexpr std::size_t kChoiceBytes = 8;
constexpr std::size_t kMaxCompiledJoints = 2;

// Lock values worth trying: inside and outside usual ranges, and not numbers at all.
const double kLockValues[] = {0.0,
                              0.5,
                              -1.0,
                              3.5,
                              1e300,
                              -1e-300,
                              std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::quiet_NaN()};

bool moving(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
         j.type == urdf::Joint::PRISMATIC;
}

ChainOptions choose_options(const urdf::ModelInterface& model, const Choices& c) {
  std::vector<std::string> links, joints;
  for (const auto& [name, link] : model.links_) links.push_back(name);
  for (const auto& [name, joint] : model.joints_)
    if (moving(*joint)) joints.push_back(name);
  ChainOptions o;
  if (links.empty()) return o;  // urdfdom refuses a robot without links; keep going regardless
  const std::uint8_t flags = c.byte(2);
  o.root = links[c.byte(0) % links.size()];
  o.tip = links[c.byte(1) % links.size()];
  o.sagittal = flags & 1;
  o.allow_out_of_range_locks = flags & 2;
  if (flags & 4) {
    FrameSpec frame;
    frame.name = "fuzz_frame";
    frame.parent = links[c.byte(5) % links.size()];
    frame.xyz = {0.01 * c.byte(6), 0.0, -0.02};
    frame.rpy = {0.0, 0.1 * (c.byte(7) & 15), 0.0};
    o.frames.push_back(frame);
    if (flags & 8) o.tip = frame.name;
  }
  if (flags & 16) o.accept_inertia.push_back(links[c.byte(7) % links.size()]);
  const int locks = (flags >> 5) & 3;
  for (int i = 0; i < locks && !joints.empty(); ++i)
    o.locks.emplace_back(joints[c.byte(3 + i) % joints.size()],
                         kLockValues[(c.byte(6) >> (2 * i)) & 7]);
  return o;
}

void exercise(const std::string& xml, const Choices& c) {
  const LoadedUrdf urdf = load_urdf_string(xml, "fuzz.urdf");
  const Model model = build_chain(urdf, choose_options(*urdf.model, c));
  require(model.nq() >= 1 && model.bodies.size() == model.joints.size() + 1, kName,
          "a chain without joints, or bodies and joints that do not match");
  (void)chain_summary(model);
  (void)json_text(chain_json(model));
  (void)codegen::model_hash(model);
  if (model.joints.size() > kMaxCompiledJoints) return;
  const codegen::Compiled compiled = codegen::compile(model);
  const std::vector<double> zero(model.joints.size(), 0.0);
  (void)json_text(evaluation_json(model, compiled.program, zero, zero, zero));
  (void)codegen::generate_kernels(model, compiled, "fuzz", "safegen generate fuzz.urdf");
}

}  // namespace
}  // namespace safemotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safemotion::fuzz;
  const Choices choices(data, size, kChoiceBytes);
  const std::string xml = choices.rest(data, size);
  expect_only_user_errors(kName, [&] { exercise(xml, choices); });
  return 0;
}
