#pragma once
// The prediction models' view of the world's REMUS 100 coefficients: Prestero's values are for
// rho = 1030 kg/m^3, so hydrodynamic coefficients and the buoyancy scale with the water density
// (as in the plant, engine/plant/remus100_model.h).

#include "engine/spec/remus100_coefficients.h"

namespace auvsim {

Remus100Coefficients DensityScaled(const Remus100Coefficients& c, double water_density);

}  // namespace auvsim
