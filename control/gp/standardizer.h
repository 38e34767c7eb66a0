#pragma once
// Per-column standardisation (x - mean) / scale. The GPs work in standardised coordinates so
// one set of hyperparameter bounds and starts fits every input and output; a zero-mean GP on
// standardised outputs is a GP with constant prior mean equal to the sample mean.

#include <Eigen/Core>

namespace auvsim {

struct Standardizer {
  Eigen::VectorXd mean;
  Eigen::VectorXd scale;  // population standard deviation; 1 for a constant column

  // Throws GpError on an empty or non-finite matrix.
  static Standardizer Fit(const Eigen::MatrixXd& rows);
  int dimension() const { return static_cast<int>(mean.size()); }
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& rows) const;
};

}  // namespace auvsim
