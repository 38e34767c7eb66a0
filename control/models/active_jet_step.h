#pragma once
// One step of a prediction model over second-order jets in its nonlinear variables only
// (Model::kActive, indices into [x; u], jet variable a = kActive[a]); every other state and
// input enters as a constant. The per-stage Hessians of the MPC's Lagrangian come from it, for
// the plain models and for the nominal part of the GP residual model.

#include "control/models/jet.h"

namespace auvsim {

template <class Model>
using ActiveJet2 = Jet2<static_cast<int>(Model::kActive.size())>;

template <class Model>
void StepOverActiveJets(const Model& model, const double* x, const double* u,
                        ActiveJet2<Model>* xn) {
  using J2 = ActiveJet2<Model>;
  J2 xs[Model::kNx], us[Model::kNu];
  for (int i = 0; i < Model::kNx; ++i) xs[i] = J2(x[i]);
  for (int i = 0; i < Model::kNu; ++i) us[i] = J2(u[i]);
  for (int a = 0; a < static_cast<int>(Model::kActive.size()); ++a) {
    const int v = Model::kActive[a];
    if (v < Model::kNx) {
      xs[v] = J2::Variable(x[v], a);
    } else {
      us[v - Model::kNx] = J2::Variable(u[v - Model::kNx], a);
    }
  }
  model.Step(xs, us, xn);
}

}  // namespace auvsim
