#pragma once
// Invariants a validated spec guarantees: the loader (engine/spec/validate.cc) reports the
// user's mistakes with file:line:col; code after it asserts what that established, and a
// failure here is a bug (std::logic_error naming the invariant), not a user error.

#include <stdexcept>
#include <string>

#define AUVSIM_ASSERT(condition, invariant)                                   \
  do {                                                                        \
    if (!(condition)) {                                                       \
      throw std::logic_error(std::string("invariant violated (") + __FILE__ + \
                             "): " + (invariant) + " [" #condition "]");      \
    }                                                                         \
  } while (false)
