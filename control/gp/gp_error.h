#pragma once
// The one exception type of the GP library: bad data, a kernel matrix that stays indefinite,
// a model file that does not parse. Callers (controller factory, CLI) show `what()` verbatim.

#include <stdexcept>
#include <string>

namespace auvsim {

class GpError : public std::runtime_error {
 public:
  explicit GpError(const std::string& message) : std::runtime_error("GP: " + message) {}
};

}  // namespace auvsim
