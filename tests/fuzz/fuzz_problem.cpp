// Problem YAML -> Problem -> every check `safeplan plan` makes before its solve: the chain built
// from model (the URDF named relative to the source tree), the mirror pairing, the limit
// overrides, the stated limits, and, for a model with shipped kernels (the HOAP-3 chains), the
// constraint rows, the boundary equalities, the NLP and the trajectory file's problem block.
// The NLP is built only when it is small (one solve's set-up must not dominate the input).
#include <string>

#include "runtime/kernels/kernel_set.hpp"
#include "runtime/planner/boundary.hpp"
#include "runtime/planner/nlp.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/problem/problem_file.hpp"
#include "tests/fuzz/harness.hpp"
#include "tests/fuzz/model_cache.hpp"

namespace safemotion::fuzz {
namespace {

constexpr const char* kName = "fuzz_problem";
constexpr long kMaxNlpPieces = 4096;  // grid points, or intervals x splits

bool small_nlp(const Problem& p) {
  const Discretisation& d = p.discretisation;
  const long pieces =
      d.method == MethodKind::Classical ? d.grid : static_cast<long>(d.intervals) * d.splits;
  return pieces <= kMaxNlpPieces && p.control_points <= 64;
}

void exercise(const std::string& text) {
  const Problem p = parse_problem_text(text, "fuzz.yaml", source_dir());
  const Model& chain = cached_chain_model(p.model, ".", p.source);
  planner::problem_mirror_pairing(p, chain);
  const Model limited = planner::apply_limit_overrides(chain, p.limits, p.source);
  const ConstraintOptions rows = planner::problem_constraint_options(p, limited);
  planner::check_stated_limits(limited, rows);
  const ModelWithKernels mk = with_kernels(chain, p.source, shipped_kernels(), kernel_needs(p));
  // What planner::plan does before it starts the solver.
  planner::check_problem_against_model(p, *mk.kernels);
  const std::vector<Constraint> constraints = build_constraints(limited, *mk.kernels, rows);
  planner::check_constraint_set(constraints, limited, *mk.kernels, rows, p.degree, p.source,
                                "trajectory.degree");
  const planner::BoundaryChoice boundary = planner::boundary_equalities(p, limited, *mk.kernels);
  (void)planner::problem_json(p, limited).dump();
  if (!small_nlp(p)) return;
  const planner::PlannerNlp nlp(
      *mk.kernels, planner::make_nlp_spec(
                       p, limited, planner::tightened(constraints, p.solver.margin), boundary));
  require(nlp.num_variables() >= 1, kName, "an NLP without variables");
}

}  // namespace
}  // namespace safemotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safemotion::fuzz;
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_only_user_errors(kName, [&] { exercise(text); });
  return 0;
}
