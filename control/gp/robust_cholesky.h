#pragma once
// Cholesky factorisation of a symmetric kernel matrix with escalating diagonal jitter.
// SE kernel matrices are positive semi-definite in exact arithmetic but become numerically
// singular for near-duplicate inputs or tiny noise; a little jitter restores definiteness.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace auvsim {

struct JitterOptions {
  // Jitter is relative to the mean of the diagonal: first = initial * mean, then x10 each try.
  double initial_relative = 1e-10;
  double max_relative = 1e-4;  // beyond this the factor no longer represents the kernel
};

struct CholeskyResult {
  Eigen::LLT<Eigen::MatrixXd> llt;
  double jitter = 0.0;  // absolute jitter added to the diagonal (0 when none was needed)
};

// Factorises `matrix` (symmetric; the lower triangle is read). Throws GpError naming the matrix
// size and the largest jitter tried when no jitter up to the bound makes it positive definite,
// or when the matrix has a non-finite entry.
CholeskyResult RobustCholesky(const Eigen::MatrixXd& matrix, const JitterOptions& options = {});

}  // namespace auvsim
