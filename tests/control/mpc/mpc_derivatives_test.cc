// Exact derivatives of the MPC NLP (gradient, constraint Jacobian, Lagrangian Hessian) against
// central finite differences, for every prediction model, with oriented obstacle constraints, the
// discrete-time CBF coupling (gamma < 1), soft state bounds and seabed rows, and random
// multipliers; and for the GP-MPC models (nominal + GP mean), where the tracking model's
// acceleration inputs join the Hessian.
// Tolerance: |exact - fd| <= 1e-4 * (1 + |exact|) with step 1e-6 (the FD truncation error of
// these smooth functions is ~1e-8 relative; v|v| terms are kept away from v = 0).
// MpcNlpCacheTest: the callbacks' per-point cache gives what an NLP caching nothing gives.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "control/gp/seeded_uniform.h"
#include "control/gp_mpc/gp_residual_model.h"
#include "control/gp_mpc/residual_training.h"
#include "control/models/horizontal_model.h"
#include "control/models/three_d_model.h"
#include "control/models/tracking_model.h"
#include "control/mpc/mpc_nlp_impl.h"
#include "engine/geometry/pose.h"
#include "engine/spec/world_spec.h"

namespace auvsim {
namespace {

using Ipopt::Index;

template <class Model>
MpcConfig MakeConfig(int horizon) {
  MpcConfig c;
  c.horizon = horizon;
  const int nx = Model::kNx, nu = Model::kNu;
  c.Q = Eigen::VectorXd::LinSpaced(nx, 0.5, 3.0);
  c.R = Eigen::VectorXd::Constant(nu, 0.2);
  c.S = Eigen::VectorXd::Constant(nu, 0.7);
  c.state_min = Eigen::VectorXd::Constant(nx, -kInf);
  c.state_max = Eigen::VectorXd::Constant(nx, kInf);
  c.input_min = Eigen::VectorXd::Constant(nu, -10);
  c.input_max = Eigen::VectorXd::Constant(nu, 10);
  c.obstacle_slots = 2;
  c.ball_offsets = {-0.4, 0.0, 0.4};
  c.cbf_gamma = 0.3;
  c.slack_penalty = 5.0;
  return c;
}

template <class Model>
MpcParameters MakeParameters(const MpcConfig& c, std::mt19937* rng, bool planar_only) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  MpcParameters p;
  p.x0 = Eigen::VectorXd::Zero(Model::kNx);
  p.u_prev = Eigen::VectorXd::Constant(Model::kNu, 0.3);
  for (int k = 0; k <= c.horizon; ++k) {
    Eigen::VectorXd r(Model::kNx);
    for (int i = 0; i < Model::kNx; ++i) r[i] = U(*rng);
    p.x_ref.push_back(r);
  }
  p.obstacles.assign(c.horizon + 1, std::vector<StageObstacle>(c.obstacle_slots));
  // Oriented obstacles (mesh pieces): a planar one turns about z only.
  const Mat3 turned = RotationFromEuler(Vec3(0.0, 0.0, 0.6));
  const Mat3 tilted = planar_only ? RotationFromEuler(Vec3(0.0, 0.0, -0.9))
                                  : RotationFromEuler(Vec3(0.3, -0.4, 1.1));
  for (int k = 0; k <= c.horizon; ++k) {
    p.obstacles[k][0] = {true, true, Vec3(1.0 + 0.1 * k, 0.5, 0.0), Vec3(1.5, 0.8, 1.0), turned};
    p.obstacles[k][1] = {true, planar_only, Vec3(-0.5, 1.0 - 0.05 * k, 0.3), Vec3(0.9, 1.3, 0.7),
                         tilted};
  }
  p.slot_ids = {0, 1};
  return p;
}

// A random point with velocities away from zero (|.| terms) and moderate angles.
template <class Model>
std::vector<double> RandomPoint(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> mag(0.2, 1.2), sign(0.0, 1.0);
  std::vector<double> z(n);
  for (double& v : z) v = (sign(*rng) < 0.5 ? -1 : 1) * mag(*rng);
  return z;
}

// The soft state rows on top: every state bounded on one side or both, a seabed under the hull's
// axis ends (rows on z and theta for the models that have them).
template <class Model>
MpcConfig WithSoftStateRows(MpcConfig c) {
  for (int i = 0; i < Model::kNx; ++i) {
    if (i % 3 != 2) c.state_min[i] = -0.5 - 0.1 * i;
    if (i % 3 != 1) c.state_max[i] = 0.6 + 0.1 * i;
  }
  c.soft_state_bounds = true;
  c.state_bound_penalty = 3.0;
  c.seabed_max_z = 0.4;
  c.hull_axis_ends = {-0.55, 0.45};
  return c;
}

template <class Model>
void CheckDerivatives(const Model& model, bool planar_only, bool soft_state_rows = false) {
  std::mt19937 rng(7);
  const MpcConfig config =
      soft_state_rows ? WithSoftStateRows<Model>(MakeConfig<Model>(4)) : MakeConfig<Model>(4);
  MpcNlp<Model> nlp(model, config);
  nlp.SetParameters(MakeParameters<Model>(config, &rng, planar_only));
  Index n, m, nnz_j, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  ASSERT_TRUE(nlp.get_nlp_info(n, m, nnz_j, nnz_h, style));
  std::vector<double> z = RandomPoint<Model>(n, &rng);
  // Forward speed positive and angles small keep every model in its valid region.
  for (int k = 0; k <= config.horizon; ++k) z[k * (Model::kNx + Model::kNu)] = 1.0 + 0.1 * k;
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<double> lambda(m);
  for (double& l : lambda) l = U(rng);
  const double obj_factor = 0.7;
  const double h = 1e-6;
  auto close = [](double exact, double fd) {
    return std::abs(exact - fd) <= 1e-4 * (1 + std::abs(exact));
  };

  // Gradient.
  std::vector<double> grad(n);
  nlp.eval_grad_f(n, z.data(), true, grad.data());
  for (int i = 0; i < n; ++i) {
    std::vector<double> zp = z, zm = z;
    zp[i] += h;
    zm[i] -= h;
    double fp, fm;
    nlp.eval_f(n, zp.data(), true, fp);
    nlp.eval_f(n, zm.data(), true, fm);
    EXPECT_PRED2(close, grad[i], (fp - fm) / (2 * h)) << "gradient entry " << i;
  }

  // Jacobian (dense reconstruction from the sparse triplets).
  std::vector<Index> rows(nnz_j), cols(nnz_j);
  std::vector<double> vals(nnz_j);
  nlp.eval_jac_g(n, z.data(), true, m, nnz_j, rows.data(), cols.data(), nullptr);
  nlp.eval_jac_g(n, z.data(), true, m, nnz_j, nullptr, nullptr, vals.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  for (int e = 0; e < nnz_j; ++e) J(rows[e], cols[e]) += vals[e];
  Eigen::MatrixXd Jfd(m, n);
  for (int i = 0; i < n; ++i) {
    std::vector<double> zp = z, zm = z;
    zp[i] += h;
    zm[i] -= h;
    Eigen::VectorXd gp(m), gm(m);
    nlp.eval_g(n, zp.data(), true, m, gp.data());
    nlp.eval_g(n, zm.data(), true, m, gm.data());
    Jfd.col(i) = (gp - gm) / (2 * h);
  }
  int jac_bad = 0;
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < n; ++c) jac_bad += !close(J(r, c), Jfd(r, c));
  }
  EXPECT_EQ(jac_bad, 0) << "max |J - Jfd| = " << (J - Jfd).cwiseAbs().maxCoeff();

  // Hessian of the Lagrangian vs finite differences of its gradient.
  std::vector<Index> hr(nnz_h), hc(nnz_h);
  std::vector<double> hv(nnz_h);
  nlp.eval_h(n, z.data(), true, obj_factor, m, lambda.data(), true, nnz_h, hr.data(), hc.data(),
             nullptr);
  nlp.eval_h(n, z.data(), true, obj_factor, m, lambda.data(), true, nnz_h, nullptr, nullptr,
             hv.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < nnz_h; ++e) {
    ASSERT_GE(hr[e], hc[e]) << "Hessian entries must be in the lower triangle";
    H(hr[e], hc[e]) += hv[e];
    if (hr[e] != hc[e]) H(hc[e], hr[e]) += hv[e];
  }
  Eigen::Map<const Eigen::VectorXd> lam(lambda.data(), m);
  auto lagrangian_gradient = [&](const std::vector<double>& zz) {
    std::vector<double> g(n);
    nlp.eval_grad_f(n, zz.data(), true, g.data());
    std::vector<double> v(nnz_j);
    nlp.eval_jac_g(n, zz.data(), true, m, nnz_j, nullptr, nullptr, v.data());
    Eigen::VectorXd out = obj_factor * Eigen::Map<Eigen::VectorXd>(g.data(), n);
    for (int e = 0; e < nnz_j; ++e) out[cols[e]] += lam[rows[e]] * v[e];
    return out;
  };
  Eigen::MatrixXd Hfd(n, n);
  for (int i = 0; i < n; ++i) {
    std::vector<double> zp = z, zm = z;
    zp[i] += h;
    zm[i] -= h;
    Hfd.col(i) = (lagrangian_gradient(zp) - lagrangian_gradient(zm)) / (2 * h);
  }
  int hess_bad = 0;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) hess_bad += !close(H(r, c), Hfd(r, c));
  }
  EXPECT_EQ(hess_bad, 0) << "max |H - Hfd| = " << (H - Hfd).cwiseAbs().maxCoeff();
}

// What Ipopt's callbacks give at one point: g, the Jacobian's values and the Lagrangian
// Hessian's values for fixed multipliers.
struct PointEvaluation {
  std::vector<double> g, jacobian, hessian;
};

// g with `new_x`, then the Jacobian and the Hessian with new_x false (Ipopt's order at an
// iterate); `fresh_point` false passes new_x false to g as well.
template <class Model>
PointEvaluation Evaluate(MpcNlp<Model>* nlp, const std::vector<double>& z,
                         const std::vector<double>& lambda, bool fresh_point) {
  Index n, m, nnz_j, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp->get_nlp_info(n, m, nnz_j, nnz_h, style);
  PointEvaluation out{std::vector<double>(m), std::vector<double>(nnz_j),
                      std::vector<double>(nnz_h)};
  EXPECT_TRUE(nlp->eval_g(n, z.data(), fresh_point, m, out.g.data()));
  EXPECT_TRUE(nlp->eval_jac_g(n, z.data(), false, m, nnz_j, nullptr, nullptr, out.jacobian.data()));
  EXPECT_TRUE(nlp->eval_h(n, z.data(), false, 0.7, m, lambda.data(), true, nnz_h, nullptr, nullptr,
                          out.hessian.data()));
  return out;
}

// Each callback on its own NLP with new_x true: nothing cached can leak in.
template <class Model>
PointEvaluation EvaluateUncached(const Model& model, const MpcConfig& config,
                                 const MpcParameters& parameters, const std::vector<double>& z,
                                 const std::vector<double>& lambda) {
  auto fresh = [&] {
    auto nlp = std::make_unique<MpcNlp<Model>>(model, config);
    nlp->SetParameters(parameters);
    return nlp;
  };
  Index n, m, nnz_j, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  fresh()->get_nlp_info(n, m, nnz_j, nnz_h, style);
  PointEvaluation out{std::vector<double>(m), std::vector<double>(nnz_j),
                      std::vector<double>(nnz_h)};
  fresh()->eval_g(n, z.data(), true, m, out.g.data());
  fresh()->eval_jac_g(n, z.data(), true, m, nnz_j, nullptr, nullptr, out.jacobian.data());
  fresh()->eval_h(n, z.data(), true, 0.7, m, lambda.data(), true, nnz_h, nullptr, nullptr,
                  out.hessian.data());
  return out;
}

void ExpectSame(const PointEvaluation& a, const PointEvaluation& b, const std::string& what) {
  EXPECT_EQ(a.g, b.g) << what << ": constraint values";
  EXPECT_EQ(a.jacobian, b.jacobian) << what << ": Jacobian";
  EXPECT_EQ(a.hessian, b.hessian) << what << ": Hessian";
}

// The NLP shares one evaluation per point among g, the Jacobian and the Hessian. Its results
// must be those of an NLP that caches nothing, bit for bit: at a point given with new_x true, at
// one given with new_x false that was not the last point (a caller may do that), and after new
// parameters at the same point. The dynamics rows of g come from the Jacobian's jet pass and
// must equal the double model's step exactly.
template <class Model>
void CheckCachedEvaluations(const Model& model, bool planar_only) {
  std::mt19937 rng(3);
  const MpcConfig config = MakeConfig<Model>(4);
  const MpcParameters parameters = MakeParameters<Model>(config, &rng, planar_only);
  MpcNlp<Model> nlp(model, config);
  nlp.SetParameters(parameters);
  Index n, m, nnz_j, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  ASSERT_TRUE(nlp.get_nlp_info(n, m, nnz_j, nnz_h, style));
  auto point = [&] {
    std::vector<double> z = RandomPoint<Model>(n, &rng);
    for (int k = 0; k <= config.horizon; ++k) z[k * (Model::kNx + Model::kNu)] = 1.0 + 0.1 * k;
    return z;
  };
  const std::vector<double> a = point(), b = point();
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<double> lambda(m);
  for (double& l : lambda) l = U(rng);
  const PointEvaluation reference_a = EvaluateUncached(model, config, parameters, a, lambda);
  const PointEvaluation reference_b = EvaluateUncached(model, config, parameters, b, lambda);

  constexpr int kNb = Model::kNx + Model::kNu;
  for (int k = 0; k < config.horizon; ++k) {
    double next[Model::kNx];
    model.Step(&a[k * kNb], &a[k * kNb + Model::kNx], next);
    for (int i = 0; i < Model::kNx; ++i) {
      EXPECT_EQ(reference_a.g[k * Model::kNx + i], a[(k + 1) * kNb + i] - next[i])
          << "dynamics row " << i << " of stage " << k;
    }
  }

  ExpectSame(Evaluate(&nlp, a, lambda, true), reference_a, "point a");
  ExpectSame(Evaluate(&nlp, b, lambda, true), reference_b, "point b after a");
  ExpectSame(Evaluate(&nlp, a, lambda, false), reference_a, "point a again, new_x false");
  // The Jacobian and the Hessian first at a point not cached (no g there before).
  PointEvaluation b_again = reference_b;
  ASSERT_TRUE(
      nlp.eval_jac_g(n, b.data(), false, m, nnz_j, nullptr, nullptr, b_again.jacobian.data()));
  ASSERT_TRUE(nlp.eval_h(n, b.data(), false, 0.7, m, lambda.data(), true, nnz_h, nullptr, nullptr,
                         b_again.hessian.data()));
  ASSERT_TRUE(nlp.eval_g(n, b.data(), false, m, b_again.g.data()));
  ExpectSame(b_again, reference_b, "point b, Jacobian first with new_x false");

  // New parameters (obstacles moved) at the same point: nothing of the old ones may be reused.
  MpcParameters moved = parameters;
  for (auto& stage : moved.obstacles) {
    for (StageObstacle& o : stage) o.center += Vec3(0.3, -0.2, 0.1);
  }
  nlp.SetParameters(moved);
  const PointEvaluation reference_moved = EvaluateUncached(model, config, moved, b, lambda);
  ExpectSame(Evaluate(&nlp, b, lambda, false), reference_moved, "point b, moved obstacles");
}

TEST(MpcNlpCacheTest, HorizontalModelCachedEvaluationsMatchUncached) {
  CheckCachedEvaluations(HorizontalModel(Remus100Coefficients{}, 0.1), true);
}

TEST(MpcNlpCacheTest, ThreeDModelCachedEvaluationsMatchUncached) {
  CheckCachedEvaluations(ThreeDModel(Remus100Coefficients{}, 0.2), false);
}

TEST(MpcNlpCacheTest, TrackingModelCachedEvaluationsMatchUncached) {
  CheckCachedEvaluations(TrackingModel(0.1), false);
}

TEST(MpcDerivativesTest, TrackingModelMatchesFiniteDifferences) {
  CheckDerivatives(TrackingModel(0.1), false);
}

TEST(MpcDerivativesTest, TrackingModelWithSoftStateRowsMatchesFiniteDifferences) {
  CheckDerivatives(TrackingModel(0.1), false, true);
}

TEST(MpcDerivativesTest, ThreeDModelWithSoftStateRowsMatchesFiniteDifferences) {
  CheckDerivatives(ThreeDModel(Remus100Coefficients{}, 0.2), false, true);
}

TEST(MpcDerivativesTest, HorizontalModelMatchesFiniteDifferences) {
  CheckDerivatives(HorizontalModel(Remus100Coefficients{}, 0.1), true);
}

TEST(MpcDerivativesTest, ThreeDModelMatchesFiniteDifferences) {
  // 0.2 s: two Euler substeps, so the composition is checked as well.
  CheckDerivatives(ThreeDModel(Remus100Coefficients{}, 0.2), false);
}

// A smooth synthetic residual GP for `mpc_model`'s layout, on inputs in [-1.3, 1.3] (where
// RandomPoint puts the variables), with ~1e-4 noise so the fitted noise level is realistic.
std::shared_ptr<const GpModel> SyntheticResidual(PredictionModel mpc_model) {
  const ResidualLayout layout = ResidualLayoutFor(mpc_model);
  const int d = static_cast<int>(layout.input_names.size());
  const int m = static_cast<int>(layout.output_names.size());
  std::mt19937 generator(11);
  Eigen::MatrixXd z(200, d), y(200, m);
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < d; ++j) z(i, j) = 2.6 * SeededUniform(&generator) - 1.3;
    for (int o = 0; o < m; ++o) {
      y(i, o) = 0.02 * std::sin(z(i, o % d) + z(i, d - 1 - o % d)) +
                1e-4 * (SeededUniform(&generator) - 0.5);
    }
  }
  GpTrainingOptions options;
  options.inducing_points = 30;
  options.fit.restarts = 1;
  return std::make_shared<const GpModel>(
      TrainGpModel(z, y, layout.input_names, layout.output_names, options));
}

template <class Nominal>
GpResidualModel<Nominal> WithResidual(const Nominal& nominal, PredictionModel mpc_model) {
  const ResidualLayout layout = ResidualLayoutFor(mpc_model);
  return GpResidualModel<Nominal>(nominal, SyntheticResidual(mpc_model), layout.gp_inputs,
                                  layout.velocity_indices);
}

TEST(MpcDerivativesTest, GpTrackingModelMatchesFiniteDifferences) {
  CheckDerivatives(WithResidual(TrackingModel(0.1), PredictionModel::kTracking6Dof), false);
}

TEST(MpcNlpCacheTest, GpHorizontalModelCachedEvaluationsMatchUncached) {
  CheckCachedEvaluations(
      WithResidual(HorizontalModel(Remus100Coefficients{}, 0.1), PredictionModel::kHorizontal),
      true);
}

TEST(MpcDerivativesTest, GpHorizontalModelMatchesFiniteDifferences) {
  CheckDerivatives(
      WithResidual(HorizontalModel(Remus100Coefficients{}, 0.1), PredictionModel::kHorizontal),
      true);
}

}  // namespace
}  // namespace auvsim
