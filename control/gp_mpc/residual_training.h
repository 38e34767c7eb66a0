#pragma once
// Residual learning for the GP-MPC (paper §3.4): excite the plant (with the world's currents
// and measurement noise) by seeded random piecewise-constant inputs spanning the input bounds,
// sample every controller period T, and fit one GP per velocity component to
//   d_k = nu_{k+1} - f_nom(x_k, u_k)_nu          (observed next state minus nominal prediction)
// with GP inputs z = (body velocities of the model state, model inputs). The MPC then predicts
// x_{k+1} = f_nom(x_k, u_k) + [mu_GP(z_k); 0] (eq. 54, mean only).
//
// Prediction models: "horizontal" (x = [u v r x y psi], inputs [T, delta_r]; the stern planes
// hold the initial depth with DepthAutopilot as the MPC does), "3d" (x = [u v w q r x y z
// theta psi], inputs [T, delta_r, delta_s]; the stern excitation is a random offset on top of
// the depth autopilot so the vehicle stays near its depth) and "tracking_6dof" (x = [nu eta],
// inputs u' = body accelerations reaching the plant through TrackingInversion; random velocity
// and attitude targets inside the state bounds). The nominal step uses the controller's
// coefficients (controller.mpc.nominal_coefficients, else the plant's).

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/gp/gp_model.h"
#include "engine/common/types.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

struct World;

// Which model entries the residual GP reads and writes, per prediction model.
struct ResidualLayout {
  std::vector<int> velocity_indices;  // model-state index of each GP output
  std::vector<int> gp_inputs;         // index into [x; u] (u at nx + i) of each GP input
  std::vector<std::string> input_names, output_names;
};
// From the prediction-model table: GP outputs are the model's residual velocities, GP inputs
// those velocities and every model input.
ResidualLayout ResidualLayoutFor(PredictionModel mpc_model);

// One observed transition as a residual sample, exactly as training data are made: GP input
// z = (model-state velocities, model input) and d = observed next velocities minus the nominal
// step. Also what the online update samples from the run.
class ResidualSampler {
 public:
  using StateOf = std::function<Eigen::VectorXd(const VehicleState&)>;
  using NominalStep =
      std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&)>;
  // For the world's controller.mpc.model with the controller's coefficients (the loader
  // checked that the model fits the actuation).
  explicit ResidualSampler(const World& world);
  const ResidualLayout& layout() const { return layout_; }
  void Sample(const VehicleState& from, const Eigen::VectorXd& model_input, const VehicleState& to,
              Eigen::VectorXd* z, Eigen::VectorXd* d) const;

 private:
  ResidualLayout layout_;
  StateOf state_;
  NominalStep step_;
};

struct ResidualDataSet {
  Eigen::MatrixXd inputs;     // n x (velocities + model inputs)
  Eigen::MatrixXd residuals;  // n x velocities
  ResidualLayout layout;
};

struct ResidualExcitationOptions {
  double min_hold = 2.0;  // s, each random input is held for a uniform time in [min, max]
  double max_hold = 8.0;
  unsigned seed = 1;
};

// Runs the plant for gp.excitation_duration seconds and keeps at most gp.training_points
// evenly spaced samples (the loader checked that the duration spans at least two periods).
// Throws std::runtime_error when the excitation faults the plant.
ResidualDataSet CollectResidualData(const World& world, const GpSpec& gp,
                                    const ResidualExcitationOptions& excitation = {});

// Collects the data and fits the GPs (FITC with gp.inducing_points, gp.restarts starts).
GpModel TrainResidualModel(const World& world, const GpSpec& gp,
                           const ResidualExcitationOptions& excitation = {},
                           GpTrainingReport* report = nullptr);

}  // namespace auvsim
