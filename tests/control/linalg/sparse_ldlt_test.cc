#include "control/linalg/sparse_ldlt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdlib>
#include <random>
#include <vector>

namespace auvsim::linalg {
namespace {

// A pattern and its values as triplets (lower triangle unless a test says otherwise).
struct Triplets {
  SymmetricPattern pattern;
  std::vector<double> values;
  void Add(int r, int c, double v) {
    pattern.rows.push_back(r);
    pattern.cols.push_back(c);
    values.push_back(v);
  }
};

Eigen::MatrixXd Dense(const Triplets& t) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(t.pattern.n, t.pattern.n);
  for (std::size_t k = 0; k < t.values.size(); ++k) {
    const int r = t.pattern.rows[k], c = t.pattern.cols[k];
    a(r, c) += t.values[k];
    if (r != c) a(c, r) += t.values[k];
  }
  return a;
}

int NegativeEigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((eig.array() < 0.0).count());
}

// Random sparse symmetric indefinite matrix, well conditioned (condition number below 1e4):
// about a fifth of the diagonal is zero; a chain (i, i-1) keeps it connected.
Triplets RandomSparse(int n, double density, std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-1.0, 1.0), unit(0.0, 1.0);
  for (;;) {
    Triplets t;
    t.pattern.n = n;
    for (int i = 0; i < n; ++i) {
      t.Add(i, i, unit(rng) < 0.2 ? 0.0 : 2.0 * value(rng));
      for (int j = 0; j < i; ++j) {
        if (j == i - 1 || unit(rng) < density) t.Add(i, j, value(rng));
      }
    }
    const Eigen::VectorXd eig =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Dense(t)).eigenvalues().cwiseAbs();
    if (eig.minCoeff() > 1e-4 * eig.maxCoeff()) return t;
  }
}

// The same matrix with every diagonal entry 3, 4 or 5: its first order needs no 2x2 pivot.
Triplets WithDiagonalFrom3To5(Triplets t) {
  for (std::size_t k = 0; k < t.values.size(); ++k) {
    if (t.pattern.rows[k] == t.pattern.cols[k]) t.values[k] = 3.0 + t.pattern.rows[k] % 3;
  }
  return t;
}

// The KKT matrix of a random stage-structured problem, as Ipopt assembles it: variables
// (x_0, u_0, ..., x_N) with a block-diagonal Hessian W (indefinite) plus a positive bound
// diagonal, and the rows x_0 = given, x_{k+1} = A_k x_k + B_k u_k (zero dual diagonal).
Triplets RandomKkt(int stages, int nx, int nu, std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-1.0, 1.0), unit(0.0, 1.0);
  const int stage = nx + nu;
  const int variables = stages * stage + nx, constraints = (stages + 1) * nx;
  Triplets t;
  t.pattern.n = variables + constraints;
  for (int k = 0; k <= stages; ++k) {
    const int size = k < stages ? stage : nx;
    const int first = k * stage;
    for (int i = 0; i < size; ++i) {
      t.Add(first + i, first + i, value(rng) + 0.5 * unit(rng));
      for (int j = 0; j < i; ++j) {
        if (unit(rng) < 0.5) t.Add(first + i, first + j, 0.5 * value(rng));
      }
    }
  }
  for (int i = 0; i < nx; ++i) {
    t.Add(variables + i, i, 1.0);
    t.Add(variables + i, variables + i, 0.0);
  }
  for (int k = 0; k < stages; ++k) {
    for (int i = 0; i < nx; ++i) {
      const int row = variables + (k + 1) * nx + i;
      t.Add(row, (k + 1) * stage + i, 1.0);
      for (int j = 0; j < stage; ++j) {
        t.Add(row, k * stage + j, -(j == i ? 1.0 : 0.0) - 0.1 * value(rng));
      }
      t.Add(row, row, 0.0);
    }
  }
  return t;
}

// The factor's inertia, its backward error (the residual, the factorization's own property:
// at most 1e-11 of |A||x| + |b|) and its forward error against a full-pivoting LU, which
// scales with the condition number: at most 1e-12 cond(A).
void ExpectSolvesAndCounts(const Triplets& t) {
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.Analyse(t.pattern), LdltStatus::kOk);
  const LdltReport report = ldlt.Factorize(t.values, 1e-8);
  const Eigen::MatrixXd a = Dense(t);
  ASSERT_EQ(report.status, LdltStatus::kOk);
  EXPECT_EQ(report.rank, t.pattern.n);
  EXPECT_EQ(report.negative_eigenvalues, NegativeEigenvalues(a));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::VectorXd b(t.pattern.n);
  for (int i = 0; i < t.pattern.n; ++i) b[i] = value(rng);
  const Eigen::VectorXd reference = a.fullPivLu().solve(b);
  Eigen::VectorXd x = b;
  ldlt.Solve({x.data(), static_cast<std::size_t>(x.size())});
  const Eigen::VectorXd singular = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
  const double condition = singular(0) / singular(singular.size() - 1);
  EXPECT_LE((x - reference).norm(), 1e-12 * condition * reference.norm());
  EXPECT_LE((a * x - b).norm(), 1e-11 * (a.norm() * x.norm() + b.norm()));
}

TEST(SparseLdlt, SolvesRandomSparseIndefiniteMatricesWithTheirInertia) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    ExpectSolvesAndCounts(RandomSparse(20 + 9 * trial, 0.08, rng));
  }
}

TEST(SparseLdlt, SolvesStageStructuredKktMatricesWithTheirInertia) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    ExpectSolvesAndCounts(RandomKkt(5 + 2 * trial, 6, 2, rng));
  }
}

TEST(SparseLdlt, PairsZeroDiagonalRowsIntoTwoByTwoPivots) {
  std::mt19937 rng(8);
  const Triplets t = RandomKkt(15, 6, 2, rng);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.Analyse(t.pattern), LdltStatus::kOk);
  const LdltReport report = ldlt.Factorize(t.values, 1e-8);
  ASSERT_EQ(report.status, LdltStatus::kOk);
  int pairs = 0;
  for (std::uint8_t p : ldlt.order().pairs_with_next) pairs += p;
  EXPECT_EQ(pairs, 16 * 6);  // every constraint row has its 2x2 pivot
  EXPECT_EQ(report.dense_tail, 0);
}

// A constraint row (zero diagonal) coupled to a variable with a large barrier diagonal (1e8,
// coupling 1: growth 1e8), to one with diagonal 2 (coupling 1: growth 3) and to one with
// diagonal 0.01 (coupling 0.5: growth 2.04): it pairs with the last.
// A second constraint row whose only neighbour is taken stays 1x1, and goes last.
TEST(SparseLdlt, PairsConstraintRowsWhereTheirPivotGrowsLLeast) {
  Triplets t;
  t.pattern.n = 5;
  t.Add(0, 0, 1e8);   // variable with an active bound
  t.Add(1, 1, 0.01);  // nearly free variable
  t.Add(2, 2, 2.0);   // ordinary variable
  t.Add(3, 3, 0.0);   // constraint row: x0 + 0.5 x1 + x2
  t.Add(3, 0, 1.0);
  t.Add(3, 1, 0.5);
  t.Add(3, 2, 1.0);
  t.Add(4, 4, 0.0);  // constraint row on x1 alone
  t.Add(4, 1, 1.0);
  t.Add(2, 0, 0.3);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.Analyse(t.pattern), LdltStatus::kOk);
  const PivotOrder order = ldlt.ChooseOrder(t.values);
  auto position = [&](int row) {
    return static_cast<int>(std::find(order.perm.begin(), order.perm.end(), row) -
                            order.perm.begin());
  };
  // Rows 1 and 3 form one 2x2 pivot: adjacent, the first of them flagged.
  const int first = std::min(position(1), position(3));
  EXPECT_EQ(std::abs(position(1) - position(3)), 1);
  EXPECT_EQ(order.pairs_with_next[first], 1);
  EXPECT_EQ(position(4), 4);  // unpaired: last, a 1x1 pivot
  EXPECT_EQ(order.pairs_with_next[3], 0);
  // The order factors the matrix (the last row's Schur complement is nonzero) with its inertia.
  ASSERT_TRUE(ldlt.SetOrder(order));
  const LdltReport report = ldlt.Factorize(t.values, 1e-8);
  ASSERT_EQ(report.status, LdltStatus::kOk);
  EXPECT_EQ(report.negative_eigenvalues, NegativeEigenvalues(Dense(t)));
}

TEST(SparseLdlt, SumsDuplicatesAndEitherTriangle) {
  std::mt19937 rng(2);
  const Triplets t = RandomSparse(40, 0.1, rng);
  Triplets split;
  split.pattern.n = t.pattern.n;
  for (std::size_t k = 0; k < t.values.size(); ++k) {
    const int r = t.pattern.rows[k], c = t.pattern.cols[k];
    // Half of each entry given as it is, half transposed (the same entry).
    split.Add(r, c, 0.25 * t.values[k]);
    split.Add(c, r, 0.75 * t.values[k]);
  }
  ASSERT_TRUE(Dense(split).isApprox(Dense(t) * 2.0 - Dense(t)));
  SparseLdlt a, b;
  ASSERT_EQ(a.Analyse(t.pattern), LdltStatus::kOk);
  ASSERT_EQ(b.Analyse(split.pattern), LdltStatus::kOk);
  ASSERT_EQ(a.Factorize(t.values, 1e-8).status, LdltStatus::kOk);
  ASSERT_EQ(b.Factorize(split.values, 1e-8).status, LdltStatus::kOk);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(t.pattern.n, -1.0, 1.0), y = x;
  a.Solve({x.data(), static_cast<std::size_t>(x.size())});
  b.Solve({y.data(), static_cast<std::size_t>(y.size())});
  EXPECT_LE((x - y).norm(), 1e-10 * x.norm());
}

TEST(SparseLdlt, ReportsASingularMatrixWithItsRank) {
  std::mt19937 rng(4);
  Triplets t = RandomKkt(6, 4, 2, rng);
  // A second copy of the last dynamics row: the constraint Jacobian loses a rank.
  const int n = t.pattern.n;
  t.pattern.n = n + 1;
  const std::size_t count = t.values.size();
  for (std::size_t k = 0; k < count; ++k) {
    if (t.pattern.rows[k] == n - 1 && t.pattern.cols[k] < n - 1) {
      t.Add(n, t.pattern.cols[k], t.values[k]);
    }
  }
  t.Add(n, n, 0.0);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.Analyse(t.pattern), LdltStatus::kOk);
  const LdltReport report = ldlt.Factorize(t.values, 1e-8);
  EXPECT_EQ(report.status, LdltStatus::kSingular);
  EXPECT_EQ(report.rank, n);
  EXPECT_GT(report.dense_tail, 0);
}

TEST(SparseLdlt, ReordersWhenTheStoredOrderFailsAPivot) {
  std::mt19937 rng(9);
  Triplets t = WithDiagonalFrom3To5(RandomSparse(120, 0.04, rng));
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.Analyse(t.pattern), LdltStatus::kOk);
  ASSERT_EQ(ldlt.Factorize(t.values, 1e-8).status, LdltStatus::kOk);
  const int first_pivot = ldlt.order().perm[0];
  ASSERT_EQ(ldlt.order().pairs_with_next[0], 0);
  // The same pattern with the first stored pivot's diagonal zero: that 1x1 pivot must fail.
  for (std::size_t k = 0; k < t.values.size(); ++k) {
    if (t.pattern.rows[k] == first_pivot && t.pattern.cols[k] == first_pivot) t.values[k] = 0.0;
  }
  const LdltReport report = ldlt.Factorize(t.values, 1e-8);
  ASSERT_EQ(report.status, LdltStatus::kOk);
  EXPECT_TRUE(report.reordered);
  EXPECT_EQ(report.dense_tail, 0);
  EXPECT_NE(ldlt.order().perm[0], first_pivot);
  EXPECT_EQ(report.negative_eigenvalues, NegativeEigenvalues(Dense(t)));
  Eigen::VectorXd x = Eigen::VectorXd::Ones(t.pattern.n);
  ldlt.Solve({x.data(), static_cast<std::size_t>(x.size())});
  EXPECT_LE((Dense(t) * x - Eigen::VectorXd::Ones(t.pattern.n)).norm(), 1e-10 * x.norm());
}

// The stored order's pivot three positions from the end made exactly zero (its Schur
// complement entry cancelled): the last rows are factored densely, without a new order, and
// the factor still solves and counts the inertia.
TEST(SparseLdlt, FactorsTheRowsFromAFailedPivotNearTheEndDensely) {
  std::mt19937 rng(11);
  Triplets t = WithDiagonalFrom3To5(RandomSparse(120, 0.04, rng));
  const int n = t.pattern.n;
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.Analyse(t.pattern), LdltStatus::kOk);
  ASSERT_EQ(ldlt.Factorize(t.values, 1e-8).status, LdltStatus::kOk);
  const std::vector<int> perm = ldlt.order().perm;
  ASSERT_EQ(ldlt.order().pairs_with_next[n - 3], 0);
  ASSERT_EQ(ldlt.order().pairs_with_next[n - 4], 0);
  // The Schur complement at position n-3 of P A P^T, cancelled from its diagonal.
  Eigen::MatrixXd permuted(n, n);
  const Eigen::MatrixXd a = Dense(t);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) permuted(i, j) = a(perm[i], perm[j]);
  }
  const int k = n - 3;
  const Eigen::MatrixXd leading = permuted.topLeftCorner(k, k);
  const Eigen::VectorXd coupling = permuted.block(0, k, k, 1);
  const double schur = permuted(k, k) - coupling.dot(leading.ldlt().solve(coupling));
  for (std::size_t e = 0; e < t.values.size(); ++e) {
    if (t.pattern.rows[e] == perm[k] && t.pattern.cols[e] == perm[k]) t.values[e] -= schur;
  }
  const Eigen::MatrixXd changed = Dense(t);
  const Eigen::VectorXd eig =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(changed).eigenvalues().cwiseAbs();
  ASSERT_GT(eig.minCoeff(), 1e-6 * eig.maxCoeff());  // the matrix itself stays regular
  const LdltReport report = ldlt.Factorize(t.values, 1e-8);
  ASSERT_EQ(report.status, LdltStatus::kOk);
  EXPECT_FALSE(report.reordered);
  EXPECT_EQ(report.dense_tail, 3);
  EXPECT_EQ(report.rank, n);
  EXPECT_EQ(report.negative_eigenvalues, NegativeEigenvalues(changed));
  EXPECT_EQ(ldlt.View().tail, 3);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  Eigen::VectorXd x = b;
  ldlt.Solve({x.data(), static_cast<std::size_t>(x.size())});
  EXPECT_LE((changed * x - b).norm(), 1e-10 * (changed.norm() * x.norm() + b.norm()));
  EXPECT_LE((x - changed.fullPivLu().solve(b)).norm(), 1e-8 * x.norm());
}

TEST(SparseLdlt, KeepsTheOrderForLaterMatricesWithThePattern) {
  std::mt19937 rng(6);
  const Triplets first = RandomKkt(10, 6, 2, rng);
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.Analyse(first.pattern), LdltStatus::kOk);
  ASSERT_EQ(ldlt.Factorize(first.values, 1e-8).status, LdltStatus::kOk);
  const PivotOrder order = ldlt.order();
  // The next Newton step's matrix: every value moved by up to 10 %.
  Triplets next = first;
  std::uniform_real_distribution<double> change(0.9, 1.1);
  for (double& v : next.values) v *= change(rng);
  const LdltReport report = ldlt.Factorize(next.values, 1e-8);
  ASSERT_EQ(report.status, LdltStatus::kOk);
  EXPECT_FALSE(report.reordered);
  EXPECT_EQ(ldlt.order().perm, order.perm);
  EXPECT_EQ(report.negative_eigenvalues, NegativeEigenvalues(Dense(next)));
}

TEST(SparseLdlt, RejectsBadPatternsAndValues) {
  SparseLdlt ldlt;
  SymmetricPattern empty;
  EXPECT_EQ(ldlt.Analyse(empty), LdltStatus::kBadPattern);
  SymmetricPattern outside{3, {0, 3, 1}, {0, 0, -1}};
  int bad = 0;
  EXPECT_EQ(ldlt.Analyse(outside, &bad), LdltStatus::kBadPattern);
  EXPECT_EQ(bad, 2);
  SymmetricPattern mismatched{3, {0, 1}, {0}};
  EXPECT_EQ(ldlt.Analyse(mismatched), LdltStatus::kBadPattern);
  SymmetricPattern good{2, {0, 1, 1}, {0, 0, 1}};
  ASSERT_EQ(ldlt.Analyse(good), LdltStatus::kOk);
  EXPECT_EQ(ldlt.Factorize(std::vector<double>{1.0, 2.0}, 1e-8).status, LdltStatus::kBadPattern);
  PivotOrder not_a_permutation{{0, 0}, {0, 0}};
  EXPECT_FALSE(ldlt.SetOrder(not_a_permutation));
  PivotOrder dangling_pair{{0, 1}, {0, 1}};
  EXPECT_FALSE(ldlt.SetOrder(dangling_pair));
}

TEST(SparseLdlt, NeverReturnsNanOnAZeroMatrix) {
  SymmetricPattern pattern{3, {0, 1, 2, 2}, {0, 1, 2, 0}};
  SparseLdlt ldlt;
  ASSERT_EQ(ldlt.Analyse(pattern), LdltStatus::kOk);
  const LdltReport report = ldlt.Factorize(std::vector<double>(4, 0.0), 1e-8);
  EXPECT_EQ(report.status, LdltStatus::kSingular);
  EXPECT_EQ(report.rank, 0);
}

}  // namespace
}  // namespace auvsim::linalg
