// For tests that check what a user is told: the message of the UserError a callable throws.
#pragma once

#include <string>

#include "frontend/errors.hpp"

namespace safemotion::test_support {

/// The message of the UserError F throws, or "" when it throws none.
template <class F>
std::string user_error(F&& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace safemotion::test_support
