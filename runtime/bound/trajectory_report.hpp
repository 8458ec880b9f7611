// What `safeplan eval` and `safeplan bound` print: every signal of a trajectory (q, q-dot,
// q-ddot, torques, base wrench, ZMP, tip position) and every constraint, at an instant or as
// guaranteed enclosures over an interval (docs/DESIGN.md, section 8).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/bound/constraints.hpp"
#include "runtime/bound/interval_bound.hpp"
#include "runtime/kernels/model_kernels.hpp"

namespace safemotion {

/// The constraint options a trajectory file's "problem" block states (zmp.x, zmp.y as
/// [min, max], zmp.form "ratio" or "ratio_free", contact.normal_min in newtons (0 when absent),
/// clearance); limits come from the model.
/// The signal values at s in the layout of piece_enclosure.hpp (inputs, then the double kernel's
/// outputs) into V; X is scratch for the spline sample.
void point_signals(const KernelSet& k, const Trajectory& t, double s, TrajectorySample& x,
                   std::vector<double>& v);

ConstraintOptions constraint_options(const nlohmann::ordered_json& doc, const std::string& source);

/// Every signal and constraint of T at normalised time S, from the double kernel.
nlohmann::ordered_json evaluate_report(const ModelWithKernels& mk, const Trajectory& t,
                                       const std::vector<Constraint>& constraints, double s);

/// Guaranteed enclosures over [S0, S1] with the given form and splitting; with TOL > 0 each
/// constraint's maximum is bounded by adaptive bisection instead.
nlohmann::ordered_json bound_report(const ModelWithKernels& mk, const Trajectory& t,
                                    const std::vector<Constraint>& constraints, double s0,
                                    double s1, const BoundSettings& settings, double tol);

}  // namespace safemotion
