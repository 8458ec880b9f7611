// Physical validation of a parsed URDF: what urdfdom accepts but a dynamics model cannot use
// (a graph that is not a tree, a negative or non-finite mass, non-finite numbers, a zero axis,
// reversed limits). Whether an inertia is a rigid body's is a question for the chain builder
// (frontend/inertia_check.hpp): the answer's consequence depends on where the link is.
#pragma once

#include <urdf_model/model.h>

#include <string>
#include <vector>

namespace safemotion {

/// Throws UserError naming FILE and the first offending link or joint; appends warnings.
void validate_urdf(const urdf::ModelInterface& model, const std::string& file,
                   std::vector<std::string>& warnings);

}  // namespace safemotion
