#include "control/qp/riccati_ipm.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace auvsim {
namespace {

constexpr double kFractionToBoundary = 0.995;

// A slack input eliminated from the Riccati recursion: its Newton equation
//   hessian ds + w_m c (C_m dx + D_m du) + gradient = 0
// (hessian: its cost's curvature plus its rows' barrier weights; the shared row m, if any,
// with coefficient c and weight w_m) gives ds from the other variables, and substituting it
// leaves the shared row with the weight w_m rest / hessian (rest: hessian without that row's
// term) and its condensed gradient term less w_m c gradient / hessian.
struct EliminatedSlack {
  int column = 0;
  double curvature = 0.0;          // R_jj > 0
  int first_row = 0, end_row = 0;  // its rows of its own in StageWork::slack_rows
  int shared_row = -1;             // the row it softens, -1 when none
  double shared_coefficient = 0.0;
  double rest = 0.0, hessian = 0.0, gradient = 0.0;  // of the current Newton system
};

// Which inputs of a stage the Riccati recursion keeps and which slack inputs it eliminates
// (FindSlacks), decided before the stage's block sizes, and so the kernels, are chosen.
struct StageInputs {
  std::vector<int> kept;
  std::vector<EliminatedSlack> slacks;
  std::vector<std::pair<int, double>> slack_rows;  // (row, coefficient) of rows of one slack
};

// l * r, coefficient by coefficient (unrolled or with compile-time loop bounds) when both
// operands' sizes are known at compile time: Eigen's general products would otherwise take its
// blocked GEMM/GEMV kernels, whose set-up costs more than an 8 x 8 product itself. Eigen's
// products (sparse, or run-time sizes) otherwise.
template <class L, class R>
auto Times(const L& l, const R& r) {
  if constexpr (std::is_base_of_v<Eigen::DenseBase<L>, L> &&
                std::is_base_of_v<Eigen::DenseBase<R>, R> &&
                L::RowsAtCompileTime != Eigen::Dynamic && L::ColsAtCompileTime != Eigen::Dynamic &&
                R::ColsAtCompileTime != Eigen::Dynamic) {
    return l.lazyProduct(r);
  } else {
    return l * r;
  }
}

// The Cholesky factorization L L' of a small compile-time sized symmetric matrix (its lower
// triangle) and solves with it, the interface of Eigen::LLT: Eigen's runs its run-time blocked
// kernels (triangular_solve_matrix) even at 2 x 2 and 3 x 3, 2 and 8 % of the horizontal and 3-D
// QPs' solves (qp_bench); at 6 x 6 Eigen's are faster. Fails on a pivot that is not positive (or
// not a number).
template <int N>
class SmallLlt {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  void compute(const Matrix& a) {
    l_ = a;
    ok_ = true;
    for (int j = 0; j < N; ++j) {
      double pivot = l_(j, j);
      for (int k = 0; k < j; ++k) pivot -= l_(j, k) * l_(j, k);
      if (!(pivot > 0.0)) {
        ok_ = false;
        return;
      }
      pivot = std::sqrt(pivot);
      l_(j, j) = pivot;
      for (int i = j + 1; i < N; ++i) {
        double v = l_(i, j);
        for (int k = 0; k < j; ++k) v -= l_(i, k) * l_(j, k);
        l_(i, j) = v / pivot;
      }
    }
  }
  Eigen::ComputationInfo info() const { return ok_ ? Eigen::Success : Eigen::NumericalIssue; }
  // b := (L L')^-1 b, column by column.
  template <class B>
  void solveInPlace(B& b) const {
    for (int c = 0; c < b.cols(); ++c) {
      for (int i = 0; i < N; ++i) {
        double v = b(i, c);
        for (int k = 0; k < i; ++k) v -= l_(i, k) * b(k, c);
        b(i, c) = v / l_(i, i);
      }
      for (int i = N - 1; i >= 0; --i) {
        double v = b(i, c);
        for (int k = i + 1; k < N; ++k) v -= l_(k, i) * b(k, c);
        b(i, c) = v / l_(i, i);
      }
    }
  }

 private:
  Matrix l_;
  bool ok_ = false;
};

// Per-stage data of one interior-point iteration: the factorization of the Newton system's
// Riccati recursion (fixed for predictor and corrector) and the vectors of one solve with it.
// The intermediates live here too, so that their storage is reused across iterations instead of
// allocated per stage and iteration (assigned with noalias(): evaluated in place, the arithmetic
// of the local they replace). NX and NU are the state and kept-input sizes when known at compile
// time (kFixedRiccatiSizes), Eigen::Dynamic otherwise; the rows and the full inputs (with the
// eliminated slacks) are sized at run time either way.
template <int NX, int NU>
struct StageWork {
  static constexpr bool kFixed = NX != Eigen::Dynamic;
  using MatrixXX = Eigen::Matrix<double, NX, NX>;
  using MatrixUX = Eigen::Matrix<double, NU, NX>;
  using MatrixUU = Eigen::Matrix<double, NU, NU>;
  using VectorX = Eigen::Matrix<double, NX, 1>;
  using VectorU = Eigen::Matrix<double, NU, 1>;
  // The dynamics. Sparse at run-time sizes and at the larger fixed ones: the MPC's carry
  // identity and zero blocks (the previous input in the state), and the products of the 13- and
  // 18-state ones cost more dense, even unrolled, than through the sparse kernels (qp_bench on
  // the 3-D and 6-DOF QPs); dense at 8 states, where the unrolled products win (the horizontal).
  static constexpr bool kDenseDynamics = kFixed && NX <= 8;
  using StateDynamics = std::conditional_t<kDenseDynamics, MatrixXX, Eigen::SparseMatrix<double>>;
  using InputDynamics =
      std::conditional_t<kFixed, Eigen::Matrix<double, NX, NU>, Eigen::SparseMatrix<double>>;
  using Rows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  MatrixXX P;    // value-function Hessian at this stage
  MatrixUX Hux;  // S~ + B' P_{k+1} A
  MatrixUX K;    // feedback -Huu^-1 Hux
  std::conditional_t<kFixed && NU <= 3, SmallLlt<NU>, Eigen::LLT<MatrixUU>> Huu;
  VectorX p;   // value-function gradient
  VectorU kk;  // feedforward
  VectorX qt;  // reweighted gradients of the Newton QP
  VectorU rt;
  VectorX rd_x;               // Lagrangian gradient without the dynamics multipliers
  Eigen::VectorXd rd_u;       //   (every input)
  VectorX defect;             // A x + B u + b - x_next
  Eigen::VectorXd ri;         // C x + D u - t - d
  Eigen::VectorXd t, weight;  // inequality slacks, multipliers / slacks
  VectorX dx, pi;
  Eigen::VectorXd du, dt, dlambda;
  Eigen::VectorXd dt_aff, dlambda_aff;
  // Intermediates of Residuals (R u + S x over the kept inputs), of Factorize (Q + C' W C,
  // P_{k+1} A, B' P_{k+1}, Huu before factorizing), of Direction (the complementarity target,
  // its condensed gradient term, the next stage's value-function gradient at the defect) and of
  // Kkt (A' pi_{k+1}).
  VectorU cost_u;
  MatrixXX qt_hessian, pa;
  MatrixUX bp;
  MatrixUU huu;
  Eigen::VectorXd rc, v;
  VectorX g, a_pi;
  // The stage's data in the recursion's shapes (copied once per solve): the inequality rows
  // sparse (most are bounds with one entry), the dynamics, the state cost, and the kept inputs'
  // blocks of B, S, R and D; the rows' weights after the elimination, the kept part of u and du.
  Rows C, D, D_kept;
  StateDynamics A;
  InputDynamics B_kept;
  MatrixXX Q;
  MatrixUX S_kept;
  MatrixUU R_kept;
  Eigen::VectorXd reduced_weight;
  VectorU u_kept, du_kept;
};

double StepToBoundary(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
  double alpha = 1.0;
  for (int i = 0; i < v.size(); ++i) {
    if (dv[i] < 0.0) alpha = std::min(alpha, -v[i] / dv[i]);
  }
  return alpha;
}

// The nonzeros of `dense`'s columns `columns` (all of them when null) into `sparse`, in the
// storage it already has (assigning Eigen's sparseView, or an indexed view of std::vector
// indices, allocates temporaries on every call).
template <int Options>
void AssignNonzeros(const Eigen::MatrixXd& dense, const std::vector<int>* columns,
                    Eigen::SparseMatrix<double, Options>* sparse) {
  const int rows = static_cast<int>(dense.rows());
  const int cols = columns ? static_cast<int>(columns->size()) : static_cast<int>(dense.cols());
  auto at = [&](int i, int j) { return dense(i, columns ? (*columns)[j] : j); };
  constexpr bool kRowMajor = Options & Eigen::RowMajor;
  sparse->resize(rows, cols);  // keeps the nonzeros' storage
  const int outer = kRowMajor ? rows : cols, inner = kRowMajor ? cols : rows;
  for (int o = 0; o < outer; ++o) {
    sparse->startVec(o);
    for (int i = 0; i < inner; ++i) {
      const double v = kRowMajor ? at(o, i) : at(i, o);
      if (v != 0.0) sparse->insertBackByOuterInner(o, i) = v;
    }
  }
  sparse->finalize();
}

// Whether input j of stage s can be eliminated as a slack: positive diagonal cost, no cost
// coupling and no part in the dynamics.
bool IsSlackColumn(const OcpQpStage& s, int j) {
  if (!(s.R(j, j) > 0.0) || !s.B.col(j).isZero(0.0) || !s.S.row(j).isZero(0.0)) return false;
  for (int i = 0; i < s.nu(); ++i) {
    if (i != j && (s.R(i, j) != 0.0 || s.R(j, i) != 0.0)) return false;
  }
  return true;
}

// Which inputs of stage s are eliminated (slack columns whose rows no other eliminated slack
// touches and at most one of which involves other variables) and which are kept.
void FindSlacks(const OcpQpStage& s, bool eliminate, StageInputs* z, std::vector<int>* row_owner) {
  z->kept.clear();
  z->slacks.clear();
  z->slack_rows.clear();
  row_owner->assign(s.rows(), -1);
  for (int j = 0; j < s.nu(); ++j) {
    bool ok = eliminate && IsSlackColumn(s, j);
    EliminatedSlack e;
    e.column = j;
    e.first_row = static_cast<int>(z->slack_rows.size());
    for (int i = 0; ok && i < s.rows(); ++i) {
      const double c = s.D(i, j);
      if (c == 0.0) continue;
      if ((*row_owner)[i] >= 0) {
        ok = false;
        break;
      }
      bool shared = !s.C.row(i).isZero(0.0);
      for (int l = 0; l < s.nu() && !shared; ++l) shared = l != j && s.D(i, l) != 0.0;
      if (!shared) {
        z->slack_rows.emplace_back(i, c);
      } else if (e.shared_row < 0) {
        e.shared_row = i;
        e.shared_coefficient = c;
      } else {
        ok = false;
      }
    }
    if (!ok) {
      z->slack_rows.resize(e.first_row);
      z->kept.push_back(j);
      continue;
    }
    e.curvature = s.R(j, j);
    e.end_row = static_cast<int>(z->slack_rows.size());
    for (int r = e.first_row; r < e.end_row; ++r) (*row_owner)[z->slack_rows[r].first] = j;
    if (e.shared_row >= 0) (*row_owner)[e.shared_row] = j;
    z->slacks.push_back(e);
  }
}

// The stage storage of every kernel size: the run-time sized one and one per
// kFixedRiccatiSizes entry.
template <class Indices>
struct StageStorage;
template <std::size_t... I>
struct StageStorage<std::index_sequence<I...>> {
  using type = std::tuple<
      std::vector<StageWork<Eigen::Dynamic, Eigen::Dynamic>>,
      std::vector<StageWork<kFixedRiccatiSizes[I].states, kFixedRiccatiSizes[I].inputs>>...>;
};

}  // namespace

// Everything a solve writes, sized by the QP and reused by the next (Eigen reallocates a
// vector or matrix only when its size changes).
struct RiccatiIpmWorkspace {
  std::vector<StageInputs> inputs;
  StageStorage<std::make_index_sequence<kFixedRiccatiSizes.size()>>::type stages;
  OcpQpIterate iterate;
  std::vector<int> row_owner;
};

namespace {

template <int NX, int NU>
class Iteration {
 public:
  using Work = StageWork<NX, NU>;
  using VectorX = typename Work::VectorX;
  using VectorU = typename Work::VectorU;
  static constexpr bool kFixed = Work::kFixed;

  Iteration(const OcpQp& qp, RiccatiIpmWorkspace* workspace)
      : qp_(qp),
        w_(workspace->iterate),
        n_(qp.horizon()),
        inputs_(workspace->inputs),
        work_(std::get<std::vector<Work>>(workspace->stages)) {
    work_.resize(n_ + 1);
    for (int k = 0; k <= n_; ++k) {
      const OcpQpStage& s = qp_.stages[k];
      const StageInputs& in = inputs_[k];
      Work& z = work_[k];
      const int rows = s.rows();
      rows_ += rows;
      AssignNonzeros(s.C, nullptr, &z.C);
      AssignNonzeros(s.D, nullptr, &z.D);
      AssignNonzeros(s.D, &in.kept, &z.D_kept);
      z.Q = s.Q;
      if (k < n_) {
        const int kept = static_cast<int>(in.kept.size());
        if constexpr (Work::kDenseDynamics) {
          z.A = s.A;
        } else {
          AssignNonzeros(s.A, nullptr, &z.A);
        }
        if constexpr (kFixed) {
          for (int i = 0; i < kept; ++i) z.B_kept.col(i) = s.B.col(in.kept[i]);
        } else {
          AssignNonzeros(s.B, &in.kept, &z.B_kept);
        }
        z.S_kept.resize(kept, s.nx());
        z.R_kept.resize(kept, kept);
        for (int i = 0; i < kept; ++i) {
          z.S_kept.row(i) = s.S.row(in.kept[i]);
          for (int j = 0; j < kept; ++j) z.R_kept(i, j) = s.R(in.kept[i], in.kept[j]);
        }
        z.u_kept.resize(kept);
      }
      z.dt_aff.setZero(rows);
      z.dlambda_aff.setZero(rows);
    }
  }
  int rows() const { return rows_; }

  // Residuals of the current iterate (without the dynamics multipliers) and the duality measure.
  // The eliminated slacks' columns of B and S and their cost coupling are zero (IsSlackColumn):
  // their terms are left out.
  double Residuals() {
    double complementarity = 0.0;
    for (int k = 0; k <= n_; ++k) {
      const OcpQpStage& s = qp_.stages[k];
      const StageInputs& in = inputs_[k];
      Work& z = work_[k];
      const auto x = Fixed(w_.x[k]);
      const Eigen::VectorXd& u = w_.u[k];
      const Eigen::VectorXd& lambda = w_.lambda[k];
      z.rd_x = s.q;
      z.rd_x.noalias() += Times(z.Q, x);
      z.rd_x.noalias() -= z.C.transpose() * lambda;
      z.rd_u = s.r;
      z.rd_u.noalias() -= z.D.transpose() * lambda;
      if (k < n_) {
        for (int i = 0; i < z.u_kept.size(); ++i) z.u_kept[i] = u[in.kept[i]];
        z.rd_x.noalias() += Times(z.S_kept.transpose(), z.u_kept);
        z.cost_u.noalias() = Times(z.R_kept, z.u_kept);
        z.cost_u.noalias() += Times(z.S_kept, x);
        for (int i = 0; i < z.cost_u.size(); ++i) z.rd_u[in.kept[i]] += z.cost_u[i];
        for (const EliminatedSlack& e : in.slacks) z.rd_u[e.column] += e.curvature * u[e.column];
        z.defect = s.b - w_.x[k + 1];
        z.defect.noalias() += Times(z.A, x);
        z.defect.noalias() += Times(z.B_kept, z.u_kept);
      }
      z.ri = -z.t - s.d;
      z.ri.noalias() += z.C * x;
      z.ri.noalias() += z.D * u;
      complementarity += z.t.dot(lambda);
    }
    return rows_ > 0 ? complementarity / rows_ : 0.0;
  }

  // The termination measures of ComputeKktResiduals, from the residuals Residuals() just
  // computed (the same quantities, without evaluating the stage products a second time).
  // x_0 equals qp.x0 at every iterate (the directions never move it).
  KktResiduals Kkt() {
    KktResiduals out;
    for (int k = 0; k <= n_; ++k) {
      const StageInputs& in = inputs_[k];
      Work& z = work_[k];
      if (k < n_) z.a_pi.noalias() = Times(z.A.transpose(), Fixed(w_.pi[k + 1]));
      if (k > 0) {
        double worst = 0.0;
        for (int i = 0; i < z.rd_x.size(); ++i) {
          double gx = z.rd_x[i] - w_.pi[k][i];
          if (k < n_) gx += z.a_pi[i];
          worst = std::max(worst, std::abs(gx));
        }
        out.stationarity = std::max(out.stationarity, worst);
      }
      if (k < n_) {
        for (int i = 0; i < static_cast<int>(in.kept.size()); ++i) {
          const double gu = z.rd_u[in.kept[i]] + z.B_kept.col(i).dot(Fixed(w_.pi[k + 1]));
          out.stationarity = std::max(out.stationarity, std::abs(gu));
        }
        for (const EliminatedSlack& e : in.slacks) {
          out.stationarity = std::max(out.stationarity, std::abs(z.rd_u[e.column]));
        }
        out.dynamics = std::max(out.dynamics, z.defect.template lpNorm<Eigen::Infinity>());
      }
      for (int i = 0; i < z.ri.size(); ++i) {
        const double g = z.ri[i] + z.t[i];  // C x + D u - d
        out.inequality = std::max(out.inequality, -g);
        out.dual = std::max(out.dual, -w_.lambda[k][i]);
        out.complementarity = std::max(out.complementarity, std::abs(w_.lambda[k][i] * g));
      }
    }
    return out;
  }

  // The rows' weights once the slacks are eliminated (and each slack's Newton Hessian).
  static void ReduceWeights(Work& z, StageInputs& in) {
    z.reduced_weight = z.weight;
    for (EliminatedSlack& e : in.slacks) {
      e.rest = e.curvature;
      for (int r = e.first_row; r < e.end_row; ++r) {
        const auto [row, c] = in.slack_rows[r];
        e.rest += z.weight[row] * c * c;
        z.reduced_weight[row] = 0.0;
      }
      e.hessian = e.rest;
      if (e.shared_row < 0) continue;
      const double w = z.weight[e.shared_row];
      e.hessian += w * e.shared_coefficient * e.shared_coefficient;
      z.reduced_weight[e.shared_row] = w * e.rest / e.hessian;
    }
  }

  // Adds the inequality rows' barrier terms C' W C to qt_hessian and, with `inputs`, D' W C to
  // Hux and D' W D to huu (the kept inputs' columns of D; W the reduced weights): a row's outer
  // products over its nonzeros only.
  static void AddWeightedRows(Work& z, bool inputs) {
    using Row = typename Work::Rows::InnerIterator;
    for (int i = 0; i < z.reduced_weight.size(); ++i) {
      const double w = z.reduced_weight[i];
      if (w == 0.0) continue;
      for (Row a(z.C, i); a; ++a) {
        for (Row b(z.C, i); b; ++b) z.qt_hessian(a.col(), b.col()) += w * a.value() * b.value();
      }
      if (!inputs) continue;
      for (Row a(z.D_kept, i); a; ++a) {
        for (Row b(z.C, i); b; ++b) z.Hux(a.col(), b.col()) += w * a.value() * b.value();
        for (Row b(z.D_kept, i); b; ++b) z.huu(a.col(), b.col()) += w * a.value() * b.value();
      }
    }
  }

  // Factorizes the Riccati recursion of the Newton system at the current slacks/multipliers
  // (`with_barrier`), or of the cost alone (the inequality weights zero).
  // Returns the first stage whose reduced Hessian is not positive definite, or -1.
  int Factorize(bool with_barrier) {
    for (int k = n_; k >= 0; --k) {
      Work& z = work_[k];
      if (with_barrier) {
        z.weight = w_.lambda[k].cwiseQuotient(z.t);
      } else {
        z.weight.setZero(qp_.stages[k].rows());
      }
      ReduceWeights(z, inputs_[k]);
      z.qt_hessian = z.Q;
      if (k < n_) {
        z.Hux = z.S_kept;
        z.huu = z.R_kept;
      }
      AddWeightedRows(z, k < n_);
      if (k == n_) {
        z.P = z.qt_hessian;
        continue;
      }
      const typename Work::MatrixXX& pn = work_[k + 1].P;
      z.bp.noalias() = Times(z.B_kept.transpose(), pn);
      z.Hux.noalias() += Times(z.bp, z.A);
      z.huu.noalias() += Times(z.bp, z.B_kept);
      z.Huu.compute(z.huu);
      // Near convergence the barrier weights span many orders of magnitude and the recursion's
      // Schur complements lose their last digits: a reduced Hessian that should be positive
      // definite can come out marginally not. A growing diagonal shift (relative to its size)
      // recovers the direction; a genuinely indefinite one stays indefinite and is reported.
      const double size = 1.0 + z.huu.cwiseAbs().maxCoeff();
      // (The shifts accumulate in huu, which is not needed afterwards: within 1 % of the last.)
      for (double shift = 1e-12; z.Huu.info() != Eigen::Success && shift <= 1e-8; shift *= 100) {
        z.huu.diagonal().array() += shift * size;
        z.Huu.compute(z.huu);
      }
      if (z.Huu.info() != Eigen::Success) return k;
      z.K = z.Hux;
      z.Huu.solveInPlace(z.K);
      z.K = -z.K;
      if (k == 0) continue;  // x_0 is fixed: its value function is never needed
      z.pa.noalias() = Times(pn, z.A);
      z.P = z.qt_hessian;
      z.P.noalias() += Times(z.A.transpose(), z.pa);
      z.P.noalias() += z.Hux.transpose().lazyProduct(z.K);
      for (int i = 0; i < z.P.rows(); ++i) {
        for (int j = 0; j < i; ++j) z.P(i, j) = z.P(j, i) = 0.5 * (z.P(i, j) + z.P(j, i));
      }
    }
    return -1;
  }

  // One Newton direction for the complementarity target lambda t = target (per row: `rc` is
  // lambda t + correction - sigma mu, computed once in the backward pass and used again in the
  // forward one). Fills dx, du, dt, dlambda, pi.
  void Direction(double sigma_mu, bool corrector) {
    for (int k = n_; k >= 0; --k) {
      Work& z = work_[k];
      StageInputs& in = inputs_[k];
      z.rc = w_.lambda[k].cwiseProduct(z.t).array() - sigma_mu;
      if (corrector) z.rc += z.dt_aff.cwiseProduct(z.dlambda_aff);
      z.v = (z.rc + w_.lambda[k].cwiseProduct(z.ri)).cwiseQuotient(z.t);
      for (EliminatedSlack& e : in.slacks) {
        e.gradient = z.rd_u[e.column];
        for (int r = e.first_row; r < e.end_row; ++r) {
          e.gradient += in.slack_rows[r].second * z.v[in.slack_rows[r].first];
        }
        if (e.shared_row < 0) continue;
        double& v = z.v[e.shared_row];
        e.gradient += e.shared_coefficient * v;
        v -= z.weight[e.shared_row] * e.shared_coefficient * e.gradient / e.hessian;
      }
      z.qt = z.rd_x;
      z.qt.noalias() += z.C.transpose() * z.v;
      if (k == n_) {
        z.p = z.qt;
        continue;
      }
      z.rt.resize(in.kept.size());  // (an Eigen view indexed by `kept` would copy it)
      for (int i = 0; i < z.rt.size(); ++i) z.rt[i] = z.rd_u[in.kept[i]];
      z.rt.noalias() += z.D_kept.transpose() * z.v;
      const Work& next = work_[k + 1];
      z.g = next.p;
      z.g.noalias() += Times(next.P, z.defect);
      z.kk = z.rt;
      z.kk.noalias() += Times(z.B_kept.transpose(), z.g);
      z.Huu.solveInPlace(z.kk);
      z.kk = -z.kk;
      if (k > 0) {
        z.p = z.qt;
        z.p.noalias() += Times(z.A.transpose(), z.g);
        z.p.noalias() += Times(z.Hux.transpose(), z.kk);
      }
    }
    work_[0].dx.setZero(qp_.x0.size());
    for (int k = 0; k <= n_; ++k) {
      Work& z = work_[k];
      if (k < n_) {
        z.du_kept = z.kk;
        z.du_kept.noalias() += Times(z.K, z.dx);
        Work& next = work_[k + 1];
        next.dx = z.defect;
        next.dx.noalias() += Times(z.A, z.dx);
        next.dx.noalias() += Times(z.B_kept, z.du_kept);
        next.pi = next.p;
        next.pi.noalias() += Times(next.P, next.dx);
        RecoverSlacks(z, inputs_[k]);
      } else {
        z.du.resize(0);
      }
      z.dt = z.ri;
      z.dt.noalias() += z.C * z.dx;
      z.dt.noalias() += z.D * z.du;
      z.dlambda = -(z.rc + w_.lambda[k].cwiseProduct(z.dt)).cwiseQuotient(z.t);
    }
  }

  // The full du: the kept inputs' part, and each eliminated slack's from its Newton equation.
  static void RecoverSlacks(Work& z, const StageInputs& in) {
    using Row = typename Work::Rows::InnerIterator;
    z.du.resize(z.rd_u.size());
    for (int i = 0; i < static_cast<int>(in.kept.size()); ++i) z.du[in.kept[i]] = z.du_kept[i];
    for (const EliminatedSlack& e : in.slacks) {
      double coupling = 0.0;  // w_m c (C_m dx + D_m du)
      if (e.shared_row >= 0) {
        double row = 0.0;
        for (Row a(z.C, e.shared_row); a; ++a) row += a.value() * z.dx[a.col()];
        for (Row a(z.D_kept, e.shared_row); a; ++a) row += a.value() * z.du_kept[a.col()];
        coupling = z.weight[e.shared_row] * e.shared_coefficient * row;
      }
      z.du[e.column] = -(e.gradient + coupling) / e.hessian;
    }
  }

  bool DirectionFinite() const {
    for (const Work& z : work_) {
      if (!z.dx.allFinite() || !z.du.allFinite() || !z.dt.allFinite() || !z.dlambda.allFinite()) {
        return false;
      }
    }
    return true;
  }

  double MaxStep() const {
    double alpha = 1.0;
    for (int k = 0; k <= n_; ++k) {
      alpha = std::min(alpha, StepToBoundary(work_[k].t, work_[k].dt));
      alpha = std::min(alpha, StepToBoundary(w_.lambda[k], work_[k].dlambda));
    }
    return alpha;
  }

  double ComplementarityAfter(double alpha) const {
    if (rows_ == 0) return 0.0;
    double c = 0.0;
    for (int k = 0; k <= n_; ++k) {
      const Work& z = work_[k];
      c += (z.t + alpha * z.dt).dot(w_.lambda[k] + alpha * z.dlambda);
    }
    return c / rows_;
  }

  void KeepAffine() {
    for (Work& z : work_) {
      z.dt_aff = z.dt;
      z.dlambda_aff = z.dlambda;
    }
  }

  void Step(double alpha) {
    for (int k = 0; k <= n_; ++k) {
      Work& z = work_[k];
      w_.x[k] += alpha * z.dx;
      if (k < n_) w_.u[k] += alpha * z.du;
      if (k > 0) w_.pi[k] = z.pi;
      z.t += alpha * z.dt;
      w_.lambda[k] += alpha * z.dlambda;
    }
  }

  // Cold (no start): slacks at the start point's row values (at least one), multipliers at
  // mu0 / slack. Warm: each slack the larger of the start's and the row's value (where the row
  // holds, the start is primal feasible), at least sqrt(warm_mu); each multiplier the start's,
  // raised to make its product with the slack at least warm_mu * mu0.
  void InitSlacks(double mu0, const QpStart* start, double warm_mu) {
    const double slack_floor = std::sqrt(warm_mu);
    const double product_floor = warm_mu * mu0;
    for (int k = 0; k <= n_; ++k) {
      Work& z = work_[k];
      z.t = -qp_.stages[k].d;
      z.t.noalias() += z.C * w_.x[k];
      z.t.noalias() += z.D * w_.u[k];
      if (start) {
        z.t = z.t.cwiseMax(start->slack[k]).cwiseMax(slack_floor);
        w_.lambda[k] = start->lambda[k].cwiseMax(product_floor * z.t.cwiseInverse());
        continue;
      }
      z.t = z.t.cwiseMax(1.0);
      w_.lambda[k] = mu0 * z.t.cwiseInverse();
    }
  }

  void CopySlacks(std::vector<Eigen::VectorXd>* slack) const {
    slack->resize(n_ + 1);
    for (int k = 0; k <= n_; ++k) (*slack)[k] = work_[k].t;
  }

  double MaxLambda() const {
    double m = 0.0;
    for (const Eigen::VectorXd& l : w_.lambda) {
      if (l.size()) m = std::max(m, l.maxCoeff());
    }
    return m;
  }

 private:
  // A state vector of the iterate as a VectorX (of compile-time size when NX is one).
  static Eigen::Map<const VectorX> Fixed(const Eigen::VectorXd& v) {
    if constexpr (kFixed) {
      return Eigen::Map<const VectorX>(v.data());
    } else {
      return Eigen::Map<const VectorX>(v.data(), v.size());
    }
  }

  const OcpQp& qp_;
  OcpQpIterate& w_;
  int n_;
  int rows_ = 0;
  std::vector<StageInputs>& inputs_;
  std::vector<Work>& work_;
};

double DataScale(const OcpQp& qp) {
  double scale = 1.0;
  for (const OcpQpStage& s : qp.stages) {
    scale = std::max({scale, s.Q.lpNorm<Eigen::Infinity>(), s.R.lpNorm<Eigen::Infinity>(),
                      s.q.lpNorm<Eigen::Infinity>(), s.r.lpNorm<Eigen::Infinity>()});
  }
  return scale;
}

std::string NotConvexMessage(int stage) {
  return "the reduced input Hessian of stage " + std::to_string(stage) +
         " is not positive definite";
}

// Inputs from the start (zero without one), states rolled out from x0, multipliers one (InitSlacks
// sets them).
void StartPoint(const OcpQp& qp, const QpStart* start, OcpQpIterate* w) {
  const int n = qp.horizon();
  w->x.resize(n + 1);
  w->u.resize(n + 1);
  w->pi.resize(n + 1);
  w->lambda.resize(n + 1);
  w->x[0] = qp.x0;
  for (int k = 0; k <= n; ++k) {
    const OcpQpStage& s = qp.stages[k];
    const bool given_inputs = start && !start->u.empty();
    if (given_inputs) {
      w->u[k] = start->u[k];
    } else {
      w->u[k].setZero(s.nu());
    }
    w->pi[k].setZero(qp.x0.size());
    w->lambda[k].setOnes(s.rows());
    if (k < n) {
      w->x[k + 1] = s.b;
      w->x[k + 1].noalias() += s.A * w->x[k];
      if (given_inputs) w->x[k + 1].noalias() += s.B * w->u[k];
    }
  }
}

template <class Iteration>
void IterateFromStart(const RiccatiIpmOptions& options, double scale, Iteration& it,
                      QpResult& result) {
  // Convexity is decided on the cost alone: the barrier weights of the inequality rows add a
  // positive definite term that can hide a concave cost from the iterations' factorizations.
  const int concave_stage = options.check_convexity ? it.Factorize(false) : -1;
  if (concave_stage >= 0) {
    result.status = QpStatus::kNotConvex;
    result.message = NotConvexMessage(concave_stage);
    return;
  }
  const double tol = options.tolerance;
  result.status = QpStatus::kMaxIterations;
  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    const double mu = it.Residuals();
    if (iteration > 0) {
      result.residuals = it.Kkt();
      const KktResiduals& r = result.residuals;
      if (r.stationarity <= tol * scale && r.dynamics <= tol * scale && r.inequality <= tol &&
          mu <= tol) {
        result.status = QpStatus::kSolved;
        break;
      }
      if (it.MaxLambda() > 1e10 * scale && std::max(r.inequality, r.dynamics) > tol) {
        result.status = QpStatus::kInfeasible;
        result.message = "the inequality multipliers diverge (max " +
                         std::to_string(it.MaxLambda()) + ") with the constraints violated by " +
                         std::to_string(std::max(r.inequality, r.dynamics));
        break;
      }
    }
    if (iteration == options.max_iterations) break;
    const int failed_stage = it.Factorize(true);
    if (failed_stage >= 0) {
      result.status = QpStatus::kNotConvex;
      result.message = NotConvexMessage(failed_stage);
      break;
    }
    // Predictor (affine scaling), then Mehrotra's centring and second-order correction.
    it.Direction(0.0, false);
    double alpha = 1.0;
    if (it.rows() > 0) {
      const double alpha_aff = it.MaxStep();
      const double mu_aff = it.ComplementarityAfter(alpha_aff);
      const double sigma = std::pow(mu_aff / mu, 3);
      it.KeepAffine();
      // The centring target never falls below a hundredth of the tolerance: on the degenerate
      // QPs of an infeasible reference (a bound the inputs cannot leave, no interior) a full
      // predictor step drove sigma mu to ~1e-30, the complementarity collapsed while
      // stationarity stayed off, and the stopped iterate was whatever the collapse left.
      it.Direction(std::max(sigma * mu, 1e-2 * tol), true);
      alpha = std::min(1.0, kFractionToBoundary * it.MaxStep());
    }
    if (!it.DirectionFinite()) {
      result.status = QpStatus::kNumericalError;
      result.message = "non-finite Newton direction at iteration " + std::to_string(iteration);
      break;
    }
    it.Step(alpha);
    result.iterations = iteration + 1;
  }
}

// The interior-point iterations from the start in `it`'s iterate (left at the last finite
// iterate) and InitSlacks' slacks and multipliers; sets the status, iterations, residuals,
// slacks and message (not those of kMaxIterations).
template <class Iteration>
void Iterate(const OcpQp& qp, const RiccatiIpmOptions& options, const QpStart* start, Iteration& it,
             QpResult& result) {
  // The multipliers carry the units of the cost's gradient: starting them at the data's scale
  // (slack times multiplier = scale on every row) instead of at one halved the iterations of the
  // MPC's QPs, whose soft-constraint penalty makes active multipliers of that size.
  const double scale = DataScale(qp);
  it.InitSlacks(scale, start, options.warm_start_mu);
  IterateFromStart(options, scale, it, result);
  it.CopySlacks(&result.slack);
}

// Which slacks each stage eliminates; returns how many inputs every dynamics stage keeps, or -1
// when the stages keep different numbers.
int FindAllSlacks(const OcpQp& qp, bool eliminate, RiccatiIpmWorkspace* workspace,
                  QpResult* result) {
  const int n = qp.horizon();
  workspace->inputs.resize(n + 1);
  int kept = -1;
  for (int k = 0; k <= n; ++k) {
    StageInputs& in = workspace->inputs[k];
    FindSlacks(qp.stages[k], eliminate, &in, &workspace->row_owner);
    result->eliminated_slacks += static_cast<int>(in.slacks.size());
    if (k == n) break;
    const int stage_kept = static_cast<int>(in.kept.size());
    kept = k == 0 || stage_kept == kept ? stage_kept : -2;
  }
  return std::max(kept, -1);
}

// The iterations with the first kernel size of kFixedRiccatiSizes from index I that matches
// (states, kept inputs), or with run-time sized blocks.
template <std::size_t I = 0>
void IterateWithBlockSizes(const OcpQp& qp, const RiccatiIpmOptions& options, const QpStart* start,
                           int states, int kept_inputs, RiccatiIpmWorkspace* workspace,
                           QpResult& result) {
  if constexpr (I < kFixedRiccatiSizes.size()) {
    constexpr RiccatiBlockSizes kSizes = kFixedRiccatiSizes[I];
    if (!options.fixed_size_kernels || states != kSizes.states || kept_inputs != kSizes.inputs) {
      IterateWithBlockSizes<I + 1>(qp, options, start, states, kept_inputs, workspace, result);
      return;
    }
    Iteration<kSizes.states, kSizes.inputs> it(qp, workspace);
    result.fixed_size_kernels = true;
    Iterate(qp, options, start, it, result);
  } else {
    Iteration<Eigen::Dynamic, Eigen::Dynamic> it(qp, workspace);
    Iterate(qp, options, start, it, result);
  }
}

// Empty when `start` fits the QP: a vector per stage of the QP's sizes, all entries finite.
std::string ValidateQpStart(const OcpQp& qp, const QpStart& start) {
  const size_t stages = qp.stages.size();
  if ((!start.u.empty() && start.u.size() != stages) || start.slack.size() != stages ||
      start.lambda.size() != stages) {
    return "it has " + std::to_string(start.u.size()) + " input, " +
           std::to_string(start.slack.size()) + " slack and " +
           std::to_string(start.lambda.size()) + " multiplier stages for the QP's " +
           std::to_string(stages);
  }
  for (size_t k = 0; k < stages; ++k) {
    const OcpQpStage& s = qp.stages[k];
    const std::string at = " at stage " + std::to_string(k);
    if (!start.u.empty() && start.u[k].size() != s.nu()) return "input size" + at;
    if (start.slack[k].size() != s.rows()) return "slack size" + at;
    if (start.lambda[k].size() != s.rows()) return "multiplier size" + at;
    if ((!start.u.empty() && !start.u[k].allFinite()) || !start.slack[k].allFinite() ||
        !start.lambda[k].allFinite()) {
      return "non-finite entry" + at;
    }
  }
  return "";
}

}  // namespace

const char* QpStatusName(QpStatus status) {
  switch (status) {
    case QpStatus::kSolved:
      return "solved";
    case QpStatus::kMaxIterations:
      return "maximum iterations reached";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kNotConvex:
      return "not convex (reduced Hessian not positive definite)";
    case QpStatus::kNumericalError:
      return "numerical error (non-finite direction)";
    case QpStatus::kInvalidInput:
      return "invalid input";
  }
  return "unknown";
}

RiccatiIpm::RiccatiIpm(RiccatiIpmOptions options)
    : options_(options), workspace_(std::make_unique<RiccatiIpmWorkspace>()) {}

RiccatiIpm::RiccatiIpm(const RiccatiIpm& other) : RiccatiIpm(other.options_) {}

RiccatiIpm& RiccatiIpm::operator=(const RiccatiIpm& other) {
  options_ = other.options_;
  return *this;
}

RiccatiIpm::~RiccatiIpm() = default;

QpResult RiccatiIpm::Solve(const OcpQp& qp, const QpStart* start) const {
  QpResult result;
  result.message = ValidateOcpQp(qp);
  if (!result.message.empty()) {
    result.status = QpStatus::kInvalidInput;
    return result;
  }
  if (start) {
    result.warm_start = ValidateQpStart(qp, *start);
    if (!result.warm_start.empty()) {
      result.warm_start = "warm start rejected: " + result.warm_start;
      start = nullptr;
    }
  }
  const int kept_inputs = FindAllSlacks(qp, options_.eliminate_slacks, workspace_.get(), &result);
  const int states = static_cast<int>(qp.x0.size());
  OcpQpIterate& w = workspace_->iterate;
  StartPoint(qp, start, &w);
  IterateWithBlockSizes(qp, options_, start, states, kept_inputs, workspace_.get(), result);
  result.warm_started = start != nullptr;
  // A start far from the QP's solution (the problem moved: a new obstacle, a jump of the
  // reference) can stall where the cold start, centred on the data's scale, does not. A status
  // the start cannot cause (not convex: decided on the cost alone) is kept.
  if (start && result.status != QpStatus::kSolved && result.status != QpStatus::kNotConvex) {
    QpResult cold;
    cold.eliminated_slacks = result.eliminated_slacks;
    cold.warm_start = std::string("the warm solve ended ") + QpStatusName(result.status) +
                      " after " + std::to_string(result.iterations) +
                      " iterations; this is the cold start's solve";
    StartPoint(qp, nullptr, &w);
    IterateWithBlockSizes(qp, options_, nullptr, states, kept_inputs, workspace_.get(), cold);
    cold.iterations += result.iterations;
    result = std::move(cold);
  }
  result.solution = w;
  if (result.status == QpStatus::kMaxIterations) {
    result.residuals = ComputeKktResiduals(qp, w);
    result.message = "KKT residual " + std::to_string(result.residuals.Max()) + " after " +
                     std::to_string(result.iterations) + " iterations";
  }
  return result;
}

}  // namespace auvsim
