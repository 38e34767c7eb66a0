#pragma once
// The prediction models' view of the world's REMUS 100 coefficients: Prestero's values are for
// rho = 1030 kg/m^3, so hydrodynamic coefficients and the buoyancy scale with the water density
// (as in the plant, engine/plant/remus100_model.h).

#include "engine/spec/remus100_coefficients.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

Remus100Coefficients DensityScaled(const Remus100Coefficients& c, double water_density);

// The coefficients the controller's models use (controller.mpc.nominal_coefficients, else the
// plant's: vehicle.coefficients with vehicle.payload_fraction), before density scaling.
Remus100Coefficients NominalCoefficients(const WorldSpec& spec);

}  // namespace auvsim
