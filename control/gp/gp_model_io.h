#pragma once
// Trained GP models on disk: a line-based text file with a version header, every double
// written as its shortest round-trip decimal, so a loaded model predicts bit-identically.
//
//   auvsim-gp-model 1
//   approximation exact|fitc
//   inputs <d> <names...>            outputs <m> <names...>
//   input_mean / input_scale <d numbers>, output_mean / output_scale <m numbers>
//   jitter <initial_relative> <max_relative>
//   hyperparameters <output> <sf> <l_1..l_d> <sn>      (m lines, standardised units)
//   training_points <n>, then n lines of d inputs and m outputs (caller units)
//   inducing_points <M>, then M lines of d standardised inputs
//   end

#include <iosfwd>
#include <string>

#include "control/gp/gp_model.h"

namespace auvsim {

void WriteGpModel(const GpModel& model, std::ostream& out);
// `source` names the stream in error messages. Throws GpError with the line number on a
// wrong header, unsupported version, malformed or truncated content.
GpModel ReadGpModel(std::istream& in, const std::string& source);

// Throw GpError when the file cannot be written / opened (or, for loading, as ReadGpModel).
void SaveGpModel(const GpModel& model, const std::string& path);
GpModel LoadGpModel(const std::string& path);

}  // namespace auvsim
