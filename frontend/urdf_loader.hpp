// Loading a URDF with urdfdom, turning its console_bridge messages into user errors, and
// validating what urdfdom accepts but physics does not (negative mass, non-finite numbers, ...).
#pragma once

#include <urdf_model/model.h>

#include <memory>
#include <string>
#include <vector>

namespace safemotion {

struct LoadedUrdf {
  std::string path;
  std::shared_ptr<urdf::ModelInterface> model;
  std::vector<std::string> warnings;  // "FILE: link 'x': ..." lines worth showing the user
};

/// Reads and validates PATH; throws UserError naming the file and the element on bad input.
/// Inertias are checked later, by build_chain (frontend/inertia_check.hpp), which knows which
/// links are on the chain.
LoadedUrdf load_urdf(const std::string& path);

/// The same from a string (PATH is used in messages only).
LoadedUrdf load_urdf_string(const std::string& xml, const std::string& path);

}  // namespace safemotion
