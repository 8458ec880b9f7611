// Certifying and verifying a trajectory (docs/DESIGN.md, sections 3 and 8).
//
//  - certify: the guaranteed upper bound of every constraint over each of the K intervals of a
//    discretisation, with its form and splitting (the same computation the safe NLP does), against
//    the real limits with no tolerance: certified iff every bound <= its limit.
//  - dense_check: every constraint at N equally spaced points of [0, 1] (ends included), in
//    double: the worst value and where. A sample above its limit is a violation.
//  - fine_bounds: every constraint bounded over [0, 1] by uniform splitting into many
//    sub-intervals (Taylor form of order 2 intersected with the natural one, where the kernels
//    have it); a bound above the limit is refined by adaptive bisection until it proves the
//    constraint, finds it violated, or runs out of evaluations.
//  - verify_trajectory: the two independent checks `safeplan verify` runs on a trajectory file,
//    with the constraints rebuilt from the file's model and "problem" block (no limit looser than
//    the URDF's) or from a problem file the user trusts: certified safe iff no sample violates,
//    every fine bound is within its limit, the file's integrity holds (integrity.hpp) and the
//    trajectory is what its "problem" block's cyclic and rest conditions say (continuity.hpp).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/bound/constraints.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/kernels/model_kernels.hpp"
#include "runtime/problem/problem.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::planner {

struct CertificateEntry {
  int constraint = 0;
  int interval = 0;           // -1 for an instant constraint (Constraint::at)
  double s0 = 0.0, s1 = 0.0;  // s0 == s1 == at for an instant constraint
  double bound = 0.0;         // guaranteed: g(s) <= bound for s in [s0, s1]
  double limit = 0.0;
  double margin() const { return limit - bound; }
};

struct Certificate {
  Discretisation settings;  // form, order, intervals, splits (and tol) used
  bool certified = false;
  std::string failure;                    // why not certified (empty when certified)
  std::vector<CertificateEntry> entries;  // interval-major, constraint order within; then the
                                          // instant constraints
  double worst_margin = 0.0;
  long evaluations = 0;
  double seconds = 0.0;
};

/// Bounds every constraint over each interval of SETTINGS (intervals, splits, form, order; tol >
/// 0: adaptive bisection to tol). Never throws: a failure to bound, or a floating-point environment
/// that cannot support sound bounds (runtime/numeric/fp_environment.hpp), is reported as not
/// certified.
Certificate certify(const KernelSet& kernels, const Trajectory& trajectory,
                    const std::vector<Constraint>& constraints, const Discretisation& settings);

struct DenseCheck {
  int samples = 0;
  struct Item {
    double worst = 0.0;  // the largest sampled g(s)
    double at = 0.0;     // its s
  };
  std::vector<Item> items;  // one per constraint
  bool violated = false;
  double seconds = 0.0;
};

/// Called with each sample's s and signals (piece_enclosure.hpp layout), for what else a caller
/// wants from the same pass.
using SampleObserver = std::function<void(double s, const std::vector<double>& signals)>;

DenseCheck dense_check(const KernelSet& kernels, const Trajectory& trajectory,
                       const std::vector<Constraint>& constraints, int samples,
                       const SampleObserver& observe = {});

struct FineSettings {
  int splits = 1024;            // uniform sub-intervals of [0, 1]
  long max_refinement = 20000;  // adaptive evaluations per constraint, when refining
  bool taylor = true;           // the Taylor form of order 2 when the kernels have it
};

struct FineBounds {
  BoundSettings settings;
  struct Item {
    double bound = 0.0;  // guaranteed upper bound of max g over [0, 1]
    double lower = 0.0;  // a guaranteed lower bound of max g (from point enclosures), when refined
    bool refined = false;
  };
  std::vector<Item> items;
  bool certified = false;
  long evaluations = 0;
  double seconds = 0.0;
};

FineBounds fine_bounds(const KernelSet& kernels, const Trajectory& trajectory,
                       const std::vector<Constraint>& constraints, const FineSettings& settings,
                       const DenseCheck* dense = nullptr);

struct Verification {
  std::vector<Constraint> constraints;  // the checked set (planner::DocumentConstraints)
  std::vector<std::string> problems;    // integrity lines (integrity.hpp): each one fails
  DenseCheck dense;
  FineBounds bounds;
  bool certified = false;
  nlohmann::ordered_json report;  // what `safeplan verify` prints
};

/// The kernels verify_trajectory calls for DOC: the Taylor ones only when its certificate was
/// made with the centred or Taylor form (or names none), so that checking a natural-form plan
/// never compiles them.
KernelNeeds verify_kernel_needs(const TrajectoryDocument& doc);

/// The independent check of a trajectory file (DOC, read from SOURCE; MK its model and kernels)
/// against the constraints it states, none looser than the URDF's, or against TRUSTED (a problem
/// file the user gave) when not null; plus the file's integrity (integrity.hpp). The fine bounds
/// use the Taylor form when FINE.taylor and verify_kernel_needs(DOC) ask for it, else the
/// natural one.
/// Throws FpEnvironmentError (a UserError) when the floating-point environment is unsound.
Verification verify_trajectory(const TrajectoryDocument& doc, const ModelWithKernels& mk,
                               const std::string& source, int samples,
                               const FineSettings& fine = {}, const Problem* trusted = nullptr,
                               bool walk_step = false);

nlohmann::ordered_json certificate_json(const Certificate& c,
                                        const std::vector<Constraint>& constraints);
nlohmann::ordered_json dense_json(const DenseCheck& d, const std::vector<Constraint>& constraints);

}  // namespace safemotion::planner
