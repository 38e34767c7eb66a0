#include "control/models/three_d_model.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace auvsim {

ThreeDModel::ThreeDModel(const Remus100Coefficients& c, double period)
    : c_(c),
      period_(period),
      substeps_(std::max(1, static_cast<int>(std::ceil(period / 0.1 - 1e-9)))),
      m_(c.W / c.g) {
  // Prestero's mass matrix (eq. 6.8, docs/references.md#remus-conventions) restricted to
  // [u v w q r] with xg = yg = 0.
  Eigen::Matrix<double, 5, 5> mass;
  const double mzg = m_ * c.zg;
  mass << m_ - c.Xud, 0, 0, mzg, 0,      //
      0, m_ - c.Yvd, 0, 0, -c.Yrd,       //
      0, 0, m_ - c.Zwd, -c.Zqd, 0,       //
      mzg, 0, -c.Mwd, c.Iyy - c.Mqd, 0,  //
      0, -c.Nvd, 0, 0, c.Izz - c.Nrd;
  inv_mass_ = mass.inverse();
}

}  // namespace auvsim
