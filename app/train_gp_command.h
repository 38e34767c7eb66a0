#pragma once
// `auvsim train-gp WORLD --out model.gp`: excites the world's plant, fits the GP residual of
// controller.mpc.model's nominal model with controller.gp's sizes and writes the model file
// that controller.gp.model loads.

#include "app/command_line.h"

namespace auvsim {

int TrainGpCommand(const CommandLine& cl);

}  // namespace auvsim
