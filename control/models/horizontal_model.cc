#include "control/models/horizontal_model.h"

#include <algorithm>
#include <cmath>

namespace auvsim {

HorizontalModel::HorizontalModel(const Remus100Coefficients& c, double period)
    : c_(c),
      period_(period),
      substeps_(std::max(1, static_cast<int>(std::ceil(period / 0.1 - 1e-9)))),
      m_(c.W / c.g) {
  inv_mu_ = 1.0 / (m_ - c.Xud);
  const double a = m_ - c.Yvd, b = -c.Yrd, cc = -c.Nvd, d = c.Izz - c.Nrd;
  const double det = a * d - b * cc;
  inv_m2_ = {d / det, -b / det, -cc / det, a / det};
}

}  // namespace auvsim
