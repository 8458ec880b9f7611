// Trajectory or walk JSON -> validated trajectories -> what `safeplan eval`, `bound` and `verify`
// make of them (a walk: each of its first four steps, then the continuity across them): the model
// it names (relative to tests/error/cases, where the hand-written bad trajectory files live), its
// kernels (the shipped HOAP-3 sets only: no compiler runs while fuzzing), the constraints it
// states, the signals at three instants, enclosures over two pieces, and a small verification (few
// samples, coarse bounds). A file that verifies as certified must not show a violation in its own
// dense check.
#include <string>

#include "runtime/bound/trajectory_report.hpp"
#include "runtime/kernels/kernel_set.hpp"
#include "runtime/planner/certify.hpp"
#include "runtime/planner/integrity.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/planner/walk.hpp"
#include "runtime/trajectory/trajectory_file.hpp"
#include "tests/fuzz/harness.hpp"
#include "tests/fuzz/model_cache.hpp"

namespace safemotion::fuzz {
namespace {

constexpr const char* kName = "fuzz_trajectory";
constexpr int kVerifySamples = 64;
constexpr std::size_t kMaxWalkSteps = 4;  // each step costs a verification

/// What eval, bound and verify do with one trajectory document (a file, or a walk's step).
void exercise_document(const TrajectoryDocument& doc, const std::string& source) {
  const Model& model = cached_chain_model(doc.model, source_dir() + "/tests/error/cases", source);
  (void)planner::stale_model_hash(doc, model);
  const ModelWithKernels mk =
      with_kernels(model, source, shipped_kernels(), planner::verify_kernel_needs(doc));
  const std::vector<Constraint> checked = planner::document_constraints(doc, mk, source).checked;
  const Trajectory& t = doc.trajectory;
  for (double s : {0.0, 0.37, 1.0}) (void)evaluate_report(mk, t, checked, s).dump();
  const double piece = 1.0 / t.basis().num_spans();
  (void)bound_report(mk, t, checked, 0.0, piece, {Form::Natural, 2, 1}, -1.0).dump();
  (void)bound_report(mk, t, checked, 1.0 - piece, 1.0, {Form::Centered, 1, 2}, -1.0).dump();
  planner::FineSettings fine;
  fine.splits = 16;
  fine.max_refinement = 4;
  fine.taylor = false;
  const planner::Verification v = planner::verify_trajectory(doc, mk, source, kVerifySamples, fine);
  require(!v.certified || !v.dense.violated, kName,
          "certified although its own dense check found a violation");
  (void)v.report.dump();
}

void exercise(const std::string& text) {
  const std::string source = "fuzz.json";
  const nlohmann::ordered_json json = parse_json_text(text, source);
  // As safeplan verify tells them apart: a walk's steps are trajectory documents, verified one
  // by one, then checked for continuity.
  if (!planner::is_walk_document(json))
    return exercise_document(parse_trajectory(json, source), source);
  const auto steps = json.find("steps");
  if (steps == json.end() || !steps->is_array() || steps->empty()) return;
  std::vector<TrajectoryDocument> docs;
  std::vector<std::string> problems;
  for (std::size_t k = 0; k < steps->size() && k < kMaxWalkSteps; ++k) {
    const std::string step = source + ": steps[" + std::to_string(k) + "]";
    docs.push_back(parse_trajectory((*steps)[k], step));
    exercise_document(docs.back(), step);
  }
  (void)planner::walk_continuity(docs, problems).dump();
}

}  // namespace
}  // namespace safemotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safemotion::fuzz;
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_only_user_errors(kName, [&] { exercise(text); });
  return 0;
}
