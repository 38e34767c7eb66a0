#include "app/train_gp_command.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "app/exit_codes.h"
#include "control/gp/gp_model_io.h"
#include "control/gp_mpc/residual_training.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/spec/validate.h"
#include "engine/world/world.h"

namespace auvsim {

int TrainGpCommand(const CommandLine& cl) {
  LoadedWorld loaded = LoadWorldFile(cl.positional[0], cl.overrides);
  // Configuration mistakes are input errors (SpecError); failures while fitting are internal.
  ValidateResidualTraining(loaded.spec, loaded.locations);
  const World world = CompileWorld(std::move(loaded));
  const WorldSpec& spec = world.spec;
  const GpSpec& gp = spec.controller.gp;
  if (!cl.quiet) {
    std::printf(
        "train-gp: exciting the plant for %.1f s (model %s), fitting %d points, %d "
        "inducing, %d restarts\n",
        gp.excitation_duration, std::string(InfoOf(spec.controller.mpc.model).name).c_str(),
        gp.training_points, gp.inducing_points, gp.restarts);
  }
  const auto start = std::chrono::steady_clock::now();
  GpTrainingReport report;
  const GpModel model = TrainResidualModel(world, gp, {}, &report);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  SaveGpModel(model, *cl.out);
  if (!cl.quiet) {
    const GpModelData& data = model.data();
    for (std::size_t o = 0; o < data.hyperparameters.size(); ++o) {
      const SeArdHyperparameters& h = data.hyperparameters[o];
      std::printf("  %-4s sf %.4g  sn %.4g  log likelihood %.4g  (%d/%d starts converged)\n",
                  data.output_names[o].c_str(), h.signal_std, h.noise_std,
                  report.fits[o].log_marginal_likelihood, report.fits[o].starts_succeeded,
                  report.fits[o].starts_succeeded + report.fits[o].starts_failed);
    }
    std::printf("train-gp: %d training points, %d inducing, %.1f s; wrote %s\n",
                static_cast<int>(data.training_inputs.rows()), report.inducing_points, seconds,
                cl.out->c_str());
  }
  return kExitOk;
}

}  // namespace auvsim
