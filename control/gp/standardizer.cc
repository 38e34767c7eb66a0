#include "control/gp/standardizer.h"

#include <algorithm>
#include <cmath>

#include "control/gp/gp_error.h"

namespace auvsim {

Standardizer Standardizer::Fit(const Eigen::MatrixXd& rows) {
  if (rows.rows() == 0 || !rows.allFinite()) {
    throw GpError("cannot standardise an empty or non-finite data set");
  }
  Standardizer s;
  s.mean = rows.colwise().mean().transpose();
  s.scale = ((rows.rowwise() - s.mean.transpose()).colwise().squaredNorm() /
             static_cast<double>(rows.rows()))
                .transpose()
                .cwiseSqrt();
  for (Eigen::Index j = 0; j < s.scale.size(); ++j) {
    // A constant column carries no information; a unit scale keeps it finite.
    if (!(s.scale(j) > 1e-12 * std::max(1.0, std::abs(s.mean(j))))) s.scale(j) = 1.0;
  }
  return s;
}

Eigen::MatrixXd Standardizer::Apply(const Eigen::MatrixXd& rows) const {
  return ((rows.rowwise() - mean.transpose()).array().rowwise() / scale.transpose().array())
      .matrix();
}

}  // namespace auvsim
