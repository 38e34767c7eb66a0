#include "control/models/model_coefficients.h"

#include <string>

namespace auvsim {
namespace {

// Scales every hydrodynamic coefficient (X*, Y*, Z*, K*, M*, N* except the propeller trial
// point) and the buoyancy; rigid-body and propeller values stay.
class Scaler {
 public:
  explicit Scaler(double factor) : factor_(factor) {}
  void Visit(const char* key, double* value) {
    const std::string k = key;
    if (k == "B") {
      *value *= factor_;
      return;
    }
    if (k == "Xprop" || k == "Kprop" || k.size() < 3) return;
    const char c = k[0];
    if (c == 'X' || c == 'Y' || c == 'Z' || c == 'K' || c == 'M' || c == 'N') *value *= factor_;
  }

 private:
  double factor_;
};

}  // namespace

Remus100Coefficients DensityScaled(const Remus100Coefficients& c, double water_density) {
  Remus100Coefficients scaled = c;
  Scaler scaler(water_density / 1030.0);
  scaled.Serialize(&scaler);
  return scaled;
}

Remus100Coefficients NominalCoefficients(const WorldSpec& spec) {
  const std::optional<Remus100Coefficients>& nominal = spec.controller.mpc.nominal_coefficients;
  return nominal ? *nominal : WithPayload(spec.vehicle.coefficients, spec.vehicle.payload_fraction);
}

}  // namespace auvsim
