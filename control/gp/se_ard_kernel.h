#pragma once
// Squared-exponential kernel with automatic relevance determination (paper eq. 47):
//   k(x, x') = sf^2 exp(-1/2 (x - x')^T diag(l)^-2 (x - x')),
// plus i.i.d. Gaussian observation noise sn^2 (eq. 51). Inputs are rows of a matrix.

#include <Eigen/Core>

namespace auvsim {

struct SeArdHyperparameters {
  double signal_std = 1.0;       // sf
  Eigen::VectorXd lengthscales;  // l_1..l_d, one per input dimension
  double noise_std = 0.1;        // sn

  int dimension() const { return static_cast<int>(lengthscales.size()); }
  // The optimiser works on theta = [log sf, log l_1..log l_d, log sn].
  Eigen::VectorXd ToLog() const;
  static SeArdHyperparameters FromLog(const Eigen::VectorXd& theta);
};

// Throws GpError when a value is non-positive or non-finite, or the dimension is not `dimension`.
void CheckHyperparameters(const SeArdHyperparameters& hyper, int dimension);

// K(A, B)_{ij} = k(a_i, b_j), noise-free.
Eigen::MatrixXd SeArdKernelMatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                  const SeArdHyperparameters& hyper);

}  // namespace auvsim
