// Whether an inertia is one a rigid body can have, and what building a chain does with a link
// whose inertia is not (docs/DESIGN.md, section 2):
//  - off the chain (the link is lumped into the chain body it hangs from): lumped as given (its
//    mass, centre of mass and inertia exactly as the URDF states them) with a warning, provided
//    the chain body it is lumped into still has a rigid body's inertia;
//  - on the chain (a link of the root-tip path, or any link of a body that lumping makes
//    impossible): a UserError naming the file and the link, unless the user accepts the link's
//    inertia (--accept-inertia LINK, model.accept_inertia), which is then used as given with a
//    warning.
// Non-finite values and negative masses never get here: loading the URDF refuses them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "frontend/model.hpp"

namespace safemotion {

/// Eigenvalues of a symmetric 3x3 matrix, ascending (cyclic Jacobi; exact enough for validation).
std::array<double, 3> symmetric_eigenvalues(const Mat3<double>& m);

/// Why INERTIA (about a centre of mass) is the inertia of no rigid body, as "principal moments
/// A, B, C: ...", or "" when it is one: positive semi-definite, and its largest principal moment
/// at most the sum of the other two (the triangle inequality), both to a relative 1e-9 so that
/// the rounding of a file's decimals or of lumping is no defect.
std::string inertia_defect(const Mat3<double>& inertia);

/// A link with mass whose inertia is no rigid body's, as the chain builder lumped it.
struct DefectiveInertia {
  std::string link;
  int body = 0;           // the chain body it was lumped into
  bool on_chain = false;  // a link of the root-tip path
  std::string defect;     // inertia_defect() of the link's own inertia
};

/// Applies the policy above to MODEL, built with OPTIONS from URDF_PATH, whose lumping met the
/// DEFECTIVE links: throws UserError, or appends one warning per defective link (and per
/// accepted body) to model.warnings. OPTIONS.accept_inertia must name links of the URDF.
void check_inertias(const std::vector<DefectiveInertia>& defective, const std::string& urdf_path,
                    const ChainOptions& options, Model& model);

}  // namespace safemotion
