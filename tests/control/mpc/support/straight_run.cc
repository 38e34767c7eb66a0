#include "tests/control/mpc/support/straight_run.h"

#include "control/models/horizontal_model.h"
#include "control/mpc/mpc_nlp_impl.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

MpcConfig StraightRunConfig(int horizon, double rudder, double s) {
  MpcConfig c;
  c.horizon = horizon;
  c.Q = (Eigen::VectorXd(6) << 10, 1, 1, 1, 1, 5).finished();
  c.R = Eigen::VectorXd::Constant(2, 0.01);
  c.S = Eigen::VectorXd::Constant(2, s);
  c.state_min = Eigen::VectorXd::Constant(6, -kInf);
  c.state_max = Eigen::VectorXd::Constant(6, kInf);
  c.input_min = (Eigen::VectorXd(2) << 0, -rudder).finished();
  c.input_max = (Eigen::VectorXd(2) << 9, rudder).finished();
  return c;
}

MpcParameters StraightRunParameters(int horizon, const Eigen::VectorXd& x0,
                                    const Eigen::VectorXd& u_prev) {
  MpcParameters p;
  p.x0 = x0;
  p.u_prev = u_prev;
  p.x_ref.assign(horizon + 1, (Eigen::VectorXd(6) << 1.5, 0, 0, 0, 0, 0).finished());
  for (int k = 0; k <= horizon; ++k) p.x_ref[k][3] = 1.5 * 0.1 * k;
  p.obstacles.assign(horizon + 1, {});
  return p;
}

Ipopt::SmartPtr<MpcNlpBase> HorizontalNlp(const MpcConfig& config) {
  return new MpcNlp<HorizontalModel>(HorizontalModel(Remus100Coefficients{}, 0.1), config);
}

}  // namespace auvsim
