#pragma once
// The reference for the Riccati interior point: the same stage-structured QP flattened into one
// sparse NLP and solved by Ipopt (MUMPS) to a tight tolerance.

#include <Eigen/Core>

#include <string>

#include "control/qp/ocp_qp.h"

namespace auvsim::testing {

struct IpoptQpSolution {
  bool ok = false;
  std::string status;
  OcpQpIterate primal;  // x, u only
  double objective = 0.0;
};

IpoptQpSolution SolveWithIpopt(const OcpQp& qp);

// The QP's objective at (x, u).
double QpObjective(const OcpQp& qp, const OcpQpIterate& w);

}  // namespace auvsim::testing
