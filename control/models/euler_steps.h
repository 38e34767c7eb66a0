#pragma once
// One prediction interval of a continuous model as `substeps` explicit Euler steps, for any
// scalar type S (double or the derivative jets of control/models/jet.h).

namespace auvsim {

// `model.Rates(state, inputs, rates)` gives the time derivative of a kNx-state.
template <int kNx, class Model, class S>
void EulerSteps(const Model& model, double period, int substeps, const S* x, const S* in, S* xn) {
  S s[kNx];
  for (int i = 0; i < kNx; ++i) s[i] = x[i];
  const double h = period / substeps;
  for (int k = 0; k < substeps; ++k) {
    S d[kNx];
    model.Rates(s, in, d);
    for (int i = 0; i < kNx; ++i) s[i] = s[i] + h * d[i];
  }
  for (int i = 0; i < kNx; ++i) xn[i] = s[i];
}

}  // namespace auvsim
