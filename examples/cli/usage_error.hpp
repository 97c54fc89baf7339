// The usage error of the gaitkin command, for the code that does not include CLI11 (the gom
// path, common.cpp).
#pragma once

#include <stdexcept>

namespace gaitkin::cli {

/// A usage error found after parsing (options that do not go together, a missing TRIAL):
/// printed as one line, exit status 2, as CLI11's own parse errors.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace gaitkin::cli
