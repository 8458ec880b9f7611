// What `safeplan verify` checks beyond the motion itself: that a trajectory file's certificate
// belongs to this robot and this constraint set, that the file has not loosened what the robot
// allows, and which constraint families the verdict covers.
//
//  - model: the certificate's model_hash against the model built from the URDF now (SHA-256 of
//    its canonical text, codegen/model_hash.hpp): a mismatch means the URDF (or the chain) changed
//    since the certificate was made.
//  - constraint set: the certificate's constraints_hash against the set the file states.
//  - claim: a file that says "certified": true must carry a certificate whose every entry is
//    within its limit and whose rows and limits are exactly the stated set's, on every interval.
//  - loosened: the overrides of the file's "problem" block that are looser than the URDF.
//  - coverage: the families checked (positions, velocities, torques, balance, contact,
//    clearance) and those that are not (with why).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/kernels/model_kernels.hpp"
#include "runtime/planner/setup.hpp"
#include "runtime/trajectory/trajectory_file.hpp"

namespace safemotion::planner {

struct Integrity {
  bool ok = true;                     // nothing below stops the certificate
  std::vector<std::string> problems;  // one line each, for stderr and the report
  nlohmann::ordered_json report;      // model_hash, constraints_hash, claim, loosened
};

/// The model_hash the document's certificate records, when it differs from MODEL's: the URDF
/// (or the chain) changed since the certificate was made, which voids it ("" when it matches or
/// the file records none).
std::string stale_model_hash(const TrajectoryDocument& doc, const Model& model);

/// TRUSTED: the constraint set comes from a problem file the user gave (its constraint hash may
/// differ from the file's, which is then reported but does not fail).
Integrity check_integrity(const TrajectoryDocument& doc, const ModelWithKernels& mk,
                          const DocumentConstraints& constraints, bool trusted);

/// {"checked": [...], "not_checked": [...]}: the constraint families of CHECKED, in words.
nlohmann::ordered_json coverage_json(const std::vector<Constraint>& checked, const Model& model,
                                     const KernelSet& kernels);

}  // namespace safemotion::planner
