#include "control/gp_mpc/plan_uncertainty.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "control/gp_mpc/residual_training.h"

namespace auvsim {

std::vector<double> PositionStdAlongPlan(const std::vector<PlanStage>& stages, const GpModel& gp,
                                         const ResidualLayout& layout,
                                         const std::vector<int>& position_indices) {
  std::vector<double> out(stages.size() + 1, 0.0);
  if (stages.empty()) return out;
  const Eigen::Index nx = stages.front().x.size();
  const auto np = static_cast<Eigen::Index>(position_indices.size());
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(nx, nx);
  Eigen::VectorXd z(static_cast<Eigen::Index>(layout.gp_inputs.size()));
  Eigen::MatrixXd position(np, np);
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const PlanStage& stage = stages[k];
    for (Eigen::Index j = 0; j < z.size(); ++j) {
      const int index = layout.gp_inputs[static_cast<std::size_t>(j)];
      z[j] = index < nx ? stage.x[index] : stage.u[index - nx];
    }
    const Eigen::VectorXd variance = gp.PredictVariance(z, /*include_noise=*/false);
    sigma = stage.A * sigma * stage.A.transpose();
    for (std::size_t o = 0; o < layout.velocity_indices.size(); ++o) {
      const int v = layout.velocity_indices[o];
      sigma(v, v) += std::max(0.0, variance[static_cast<Eigen::Index>(o)]);
    }
    for (Eigen::Index a = 0; a < np; ++a) {
      for (Eigen::Index b = 0; b < np; ++b) {
        position(a, b) = sigma(position_indices[a], position_indices[b]);
      }
    }
    const double largest =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(position, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .maxCoeff();
    out[k + 1] = std::sqrt(std::max(0.0, largest));
  }
  return out;
}

}  // namespace auvsim
