#include "tests/control/qp/support/ocp_qp_ipopt.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <vector>

namespace auvsim::testing {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Variables [x_0 .. x_N, u_0 .. u_{N-1}] (x_0 fixed by its bounds); constraints: the dynamics
// rows, then every stage's inequality rows. The Hessian is the constant stage blocks.
class OcpQpTnlp final : public Ipopt::TNLP {
 public:
  explicit OcpQpTnlp(const OcpQp& qp) : qp_(qp), n_(qp.horizon()), nx_(qp.x0.size()) {
    int offset = (n_ + 1) * nx_;
    for (int k = 0; k <= n_; ++k) {
      u_offset_.push_back(offset);
      offset += qp_.stages[k].nu();
      rows_ += qp_.stages[k].rows();
    }
    vars_ = offset;
  }

  OcpQpIterate solution;
  double objective = 0.0;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = vars_;
    m = n_ * nx_ + rows_;
    nnz_jac = 0;
    nnz_h = 0;
    for (int k = 0; k <= n_; ++k) {
      const int w = nx_ + qp_.stages[k].nu();
      if (k < n_) nnz_jac += nx_ * (w + 1);
      nnz_jac += qp_.stages[k].rows() * w;
      nnz_h += w * (w + 1) / 2;
    }
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    for (int i = 0; i < vars_; ++i) {
      xl[i] = -2e19;
      xu[i] = 2e19;
    }
    for (int i = 0; i < nx_; ++i) xl[i] = xu[i] = qp_.x0[i];
    int row = 0;
    for (int k = 0; k < n_; ++k) {
      for (int i = 0; i < nx_; ++i, ++row) gl[row] = gu[row] = -qp_.stages[k].b[i];
    }
    for (int k = 0; k <= n_; ++k) {
      for (int i = 0; i < qp_.stages[k].rows(); ++i, ++row) {
        gl[row] = qp_.stages[k].d[i];
        gu[row] = 2e19;
      }
    }
    return true;
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (int i = 0; i < vars_; ++i) x[i] = 0.0;
    for (int i = 0; i < nx_; ++i) x[i] = qp_.x0[i];
    return true;
  }

  bool eval_f(Index, const Number* z, bool, Number& f) override {
    f = QpObjective(qp_, Unpack(z));
    return true;
  }

  bool eval_grad_f(Index, const Number* z, bool, Number* grad) override {
    const OcpQpIterate w = Unpack(z);
    for (int k = 0; k <= n_; ++k) {
      const OcpQpStage& s = qp_.stages[k];
      const Eigen::VectorXd gx = s.Q * w.x[k] + s.S.transpose() * w.u[k] + s.q;
      const Eigen::VectorXd gu = s.R * w.u[k] + s.S * w.x[k] + s.r;
      for (int i = 0; i < nx_; ++i) grad[k * nx_ + i] = gx[i];
      for (int i = 0; i < s.nu(); ++i) grad[u_offset_[k] + i] = gu[i];
    }
    return true;
  }

  bool eval_g(Index, const Number* z, bool, Index, Number* g) override {
    const OcpQpIterate w = Unpack(z);
    int row = 0;
    for (int k = 0; k < n_; ++k) {
      const OcpQpStage& s = qp_.stages[k];
      const Eigen::VectorXd v = s.A * w.x[k] + s.B * w.u[k] - w.x[k + 1];
      for (int i = 0; i < nx_; ++i) g[row++] = v[i];
    }
    for (int k = 0; k <= n_; ++k) {
      const OcpQpStage& s = qp_.stages[k];
      const Eigen::VectorXd v = s.C * w.x[k] + s.D * w.u[k];
      for (int i = 0; i < s.rows(); ++i) g[row++] = v[i];
    }
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* r, Index* c,
                  Number* v) override {
    int e = 0, row = 0;
    for (int k = 0; k < n_; ++k) {
      const OcpQpStage& s = qp_.stages[k];
      for (int i = 0; i < nx_; ++i, ++row) {
        for (int j = 0; j < nx_; ++j) Put(row, k * nx_ + j, s.A(i, j), &e, r, c, v);
        for (int j = 0; j < s.nu(); ++j) Put(row, u_offset_[k] + j, s.B(i, j), &e, r, c, v);
        Put(row, (k + 1) * nx_ + i, -1.0, &e, r, c, v);
      }
    }
    for (int k = 0; k <= n_; ++k) {
      const OcpQpStage& s = qp_.stages[k];
      for (int i = 0; i < s.rows(); ++i, ++row) {
        for (int j = 0; j < nx_; ++j) Put(row, k * nx_ + j, s.C(i, j), &e, r, c, v);
        for (int j = 0; j < s.nu(); ++j) Put(row, u_offset_[k] + j, s.D(i, j), &e, r, c, v);
      }
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number factor, Index, const Number*, bool, Index,
              Index* r, Index* c, Number* v) override {
    int e = 0;
    for (int k = 0; k <= n_; ++k) {
      const OcpQpStage& s = qp_.stages[k];
      const int w = nx_ + s.nu();
      Eigen::MatrixXd h(w, w);
      h << s.Q, s.S.transpose(), s.S, s.R;
      auto index = [&](int i) { return i < nx_ ? k * nx_ + i : u_offset_[k] + i - nx_; };
      for (int i = 0; i < w; ++i) {
        for (int j = 0; j <= i; ++j) {
          // Lower triangle in Ipopt's sense: row index >= column index.
          const int a = std::max(index(i), index(j)), b = std::min(index(i), index(j));
          Put(a, b, factor * h(i, j), &e, r, c, v);
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* z, const Number*, const Number*,
                         Index, const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution = Unpack(z);
    objective = obj;
  }

 private:
  static void Put(int row, int col, double value, int* e, Index* r, Index* c, Number* v) {
    if (v) {
      v[*e] = value;
    } else {
      r[*e] = row;
      c[*e] = col;
    }
    ++*e;
  }
  OcpQpIterate Unpack(const Number* z) const {
    OcpQpIterate w;
    for (int k = 0; k <= n_; ++k) {
      w.x.push_back(Eigen::Map<const Eigen::VectorXd>(z + k * nx_, nx_));
      w.u.push_back(Eigen::Map<const Eigen::VectorXd>(z + u_offset_[k], qp_.stages[k].nu()));
    }
    return w;
  }

  const OcpQp& qp_;
  int n_, nx_;
  int rows_ = 0, vars_ = 0;
  std::vector<int> u_offset_;
};

}  // namespace

double QpObjective(const OcpQp& qp, const OcpQpIterate& w) {
  double f = 0.0;
  for (int k = 0; k <= qp.horizon(); ++k) {
    const OcpQpStage& s = qp.stages[k];
    const Eigen::VectorXd& x = w.x[k];
    const Eigen::VectorXd& u = w.u[k];
    f += 0.5 * x.dot(s.Q * x) + u.dot(s.S * x) + 0.5 * u.dot(s.R * u) + s.q.dot(x) + s.r.dot(u);
  }
  return f;
}

IpoptQpSolution SolveWithIpopt(const OcpQp& qp) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);  // Ipopt relaxes by 1e-8 otherwise
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetIntegerValue("max_iter", 500);
  IpoptQpSolution out;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = "Ipopt failed to initialize";
    return out;
  }
  Ipopt::SmartPtr<OcpQpTnlp> nlp = new OcpQpTnlp(qp);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  out.ok = status == Ipopt::Solve_Succeeded;
  out.status = "Ipopt status " + std::to_string(static_cast<int>(status));
  out.primal = nlp->solution;
  out.objective = nlp->objective;
  return out;
}

}  // namespace auvsim::testing
