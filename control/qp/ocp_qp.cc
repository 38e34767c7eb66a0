#include "control/qp/ocp_qp.h"

#include <algorithm>
#include <sstream>

namespace auvsim {

OcpQpStage OcpQpStage::Zero(int nx, int nu, int rows, bool last) {
  OcpQpStage s;
  s.SetZero(nx, nu, rows, last);
  return s;
}

void OcpQpStage::SetZero(int nx, int nu, int rows, bool last) {
  const int dynamics = last ? 0 : nx;
  A.setZero(dynamics, dynamics);
  B.setZero(dynamics, last ? 0 : nu);
  b.setZero(dynamics);
  Q.setZero(nx, nx);
  S.setZero(nu, nx);
  R.setZero(nu, nu);
  q.setZero(nx);
  r.setZero(nu);
  C.setZero(rows, nx);
  D.setZero(rows, nu);
  d.setZero(rows);
}

double KktResiduals::Max() const {
  return std::max({stationarity, dynamics, inequality, dual, complementarity});
}

KktResiduals ComputeKktResiduals(const OcpQp& qp, const OcpQpIterate& w) {
  KktResiduals out;
  const int n = qp.horizon();
  out.dynamics = (w.x[0] - qp.x0).lpNorm<Eigen::Infinity>();
  for (int k = 0; k <= n; ++k) {
    const OcpQpStage& s = qp.stages[k];
    const Eigen::VectorXd& x = w.x[k];
    const Eigen::VectorXd& u = w.u[k];
    const Eigen::VectorXd& lambda = w.lambda[k];
    if (k > 0) {
      Eigen::VectorXd gx = s.Q * x + s.S.transpose() * u + s.q - w.pi[k] - s.C.transpose() * lambda;
      if (k < n) gx += s.A.transpose() * w.pi[k + 1];
      out.stationarity = std::max(out.stationarity, gx.lpNorm<Eigen::Infinity>());
    }
    if (k < n) {
      const Eigen::VectorXd gu =
          s.R * u + s.S * x + s.r + s.B.transpose() * w.pi[k + 1] - s.D.transpose() * lambda;
      out.stationarity = std::max(out.stationarity, gu.lpNorm<Eigen::Infinity>());
      out.dynamics =
          std::max(out.dynamics, (s.A * x + s.B * u + s.b - w.x[k + 1]).lpNorm<Eigen::Infinity>());
    }
    if (s.rows() > 0) {
      const Eigen::VectorXd g = s.C * x + s.D * u - s.d;
      out.inequality = std::max(out.inequality, (-g).maxCoeff());
      out.dual = std::max(out.dual, (-lambda).maxCoeff());
      out.complementarity =
          std::max(out.complementarity, lambda.cwiseProduct(g).lpNorm<Eigen::Infinity>());
    }
  }
  out.inequality = std::max(out.inequality, 0.0);
  out.dual = std::max(out.dual, 0.0);
  return out;
}

namespace {

// Whether every entry is finite: entry * 0 is NaN exactly for a NaN or infinite entry, and the
// sum propagates it. Eigen's allFinite compares x - x with itself entry by entry; this sum runs
// on its vectorized reduction (allFinite was 7 % of a 6-DOF QP's solve, qp_bench).
template <class M>
bool AllFinite(const M& m) {
  return (m.array() * 0.0).sum() == 0.0;
}

}  // namespace

std::string ValidateOcpQp(const OcpQp& qp) {
  std::ostringstream err;
  const int n = qp.horizon();
  if (n < 1) return "the QP needs at least one dynamics stage (found " + std::to_string(n) + ")";
  const int nx = static_cast<int>(qp.x0.size());
  if (!AllFinite(qp.x0)) return "x0 is not finite";
  for (int k = 0; k <= n; ++k) {
    const OcpQpStage& s = qp.stages[k];
    const int nu = s.nu(), rows = s.rows();
    // Generic: the vectors are checked as they are, not copied into matrices.
    auto bad = [&](const char* what, const auto& m, int r, int c) {
      if (m.rows() != r || m.cols() != c) {
        err << "stage " << k << ": " << what << " is " << m.rows() << "x" << m.cols()
            << ", expected " << r << "x" << c;
        return true;
      }
      if (!AllFinite(m)) {
        err << "stage " << k << ": " << what << " is not finite";
        return true;
      }
      return false;
    };
    if (k == n && nu != 0) {
      err << "stage " << k << " (the last) has " << nu << " inputs, expected 0";
      return err.str();
    }
    if (bad("Q", s.Q, nx, nx) || bad("S", s.S, nu, nx) || bad("R", s.R, nu, nu) ||
        bad("q", s.q, nx, 1) || bad("r", s.r, nu, 1) || bad("C", s.C, rows, nx) ||
        bad("D", s.D, rows, nu) || bad("d", s.d, rows, 1)) {
      return err.str();
    }
    if (k < n && (bad("A", s.A, nx, nx) || bad("B", s.B, nx, nu) || bad("b", s.b, nx, 1))) {
      return err.str();
    }
  }
  return "";
}

}  // namespace auvsim
