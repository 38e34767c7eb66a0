#pragma once
// The small MPC problem several tests of control/mpc solve: the horizontal model (0.1 s steps)
// asked to run straight along x at 1.5 m/s, states unbounded, thrust in [0, 9] N. Each test sets
// what it varies on top (rudder bound, input-change weight, state bounds, obstacles).

#include <IpSmartPtr.hpp>

#include <Eigen/Core>

#include "control/mpc/mpc_nlp.h"
#include "control/mpc/mpc_problem.h"

namespace auvsim {

// Weights Q (10, 1, 1, 1, 1, 5), R 0.01, input-change weight `s`, rudder in [-rudder, rudder].
MpcConfig StraightRunConfig(int horizon, double rudder, double s);

// Reference: surge 1.5 m/s and x advancing 0.15 m per stage from 0; no obstacle slots filled.
MpcParameters StraightRunParameters(int horizon, const Eigen::VectorXd& x0,
                                    const Eigen::VectorXd& u_prev);

// MpcNlp<HorizontalModel> with the REMUS 100 coefficients and 0.1 s steps.
Ipopt::SmartPtr<MpcNlpBase> HorizontalNlp(const MpcConfig& config);

}  // namespace auvsim
