#pragma once
// Prestero (2001) REMUS 100 parameters, Appendix B/C set (docs/references.md#prestero2001;
// why Appendix B and not strip theory: docs/references.md#remus-coefficient-sets).
// This struct *is* the coefficient table: every field has its Appendix-B default, and a world
// overrides any of them by name under `vehicle.coefficients`.
// Names follow Prestero: Xuu multiplies u|u|, Yuudr multiplies u^2*delta_r, Xud is X_{u dot}, ...
// Body origin at the centre of buoyancy; xg = yg = 0, xb = yb = zb = 0 (an xb of -0.611 m, the CB
// from the nose, would add a spurious -188 N m pitch moment: docs/references.md#remus-pitfalls).

namespace auvsim {

struct Remus100Coefficients {
  // Rigid body and hydrostatics.
  double W = 299.0;    // weight, N
  double B = 306.0;    // buoyancy, N (Table 2.3; Table A.1 prints 308)
  double g = 9.81;     // gravity used to derive m = W / g, m/s^2
  double zg = 0.0196;  // CG below CB, m
  double Ixx = 0.177;  // kg m^2 about the CB
  double Iyy = 3.45;
  double Izz = 3.45;

  // Axial and crossflow drag, rolling drag.
  double Xuu = -1.62;
  double Yvv = -1.31e3;
  double Yrr = 0.632;
  double Zww = -1.31e2;
  double Zqq = -0.632;
  double Kpp = -0.130;
  double Mww = 3.18;
  double Mqq = -1.88e2;
  double Nvv = -3.18;
  double Nrr = -9.40e1;

  // Added mass.
  double Xud = -0.930;
  double Yvd = -35.5;
  double Zwd = -35.5;
  double Kpd = -0.0704;
  double Mqd = -4.88;
  double Nrd = -4.88;
  double Yrd = 1.93;
  double Zqd = -1.93;
  double Mwd = -1.93;
  double Nvd = 1.93;

  // Added-mass cross terms and combined lift terms (Table B.1 sums).
  double Xwq = -35.5;
  double Xqq = -1.93;
  double Xvr = 35.5;
  double Xrr = -1.93;
  double Yuv = -28.6;
  double Ywp = 35.5;
  double Yur = 5.22;
  double Ypq = 1.93;
  double Zuw = -28.6;
  double Zuq = -5.22;
  double Zvp = -35.5;
  double Zrp = 1.93;
  double Muw = 24.0;
  double Muq = -2.0;
  double Mvp = -1.93;
  double Mrp = 4.86;
  double Nuv = -24.0;
  double Nwp = -1.93;
  double Nur = -2.0;
  double Npq = -4.86;

  // Fins: + rudder puts the trailing edge to port (nose to port), + stern plane trailing edge down.
  double Yuudr = 9.64;
  double Nuudr = -6.15;
  double Zuuds = -9.64;
  double Muuds = -6.15;

  // Propeller at the 1500 RPM trial point. Torque scales with thrust: K = Kprop * T / Xprop.
  double Xprop = 3.86;
  double Kprop = -0.543;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("W", &W);
    a->Visit("B", &B);
    a->Visit("g", &g);
    a->Visit("zg", &zg);
    a->Visit("Ixx", &Ixx);
    a->Visit("Iyy", &Iyy);
    a->Visit("Izz", &Izz);
    a->Visit("Xuu", &Xuu);
    a->Visit("Yvv", &Yvv);
    a->Visit("Yrr", &Yrr);
    a->Visit("Zww", &Zww);
    a->Visit("Zqq", &Zqq);
    a->Visit("Kpp", &Kpp);
    a->Visit("Mww", &Mww);
    a->Visit("Mqq", &Mqq);
    a->Visit("Nvv", &Nvv);
    a->Visit("Nrr", &Nrr);
    a->Visit("Xud", &Xud);
    a->Visit("Yvd", &Yvd);
    a->Visit("Zwd", &Zwd);
    a->Visit("Kpd", &Kpd);
    a->Visit("Mqd", &Mqd);
    a->Visit("Nrd", &Nrd);
    a->Visit("Yrd", &Yrd);
    a->Visit("Zqd", &Zqd);
    a->Visit("Mwd", &Mwd);
    a->Visit("Nvd", &Nvd);
    a->Visit("Xwq", &Xwq);
    a->Visit("Xqq", &Xqq);
    a->Visit("Xvr", &Xvr);
    a->Visit("Xrr", &Xrr);
    a->Visit("Yuv", &Yuv);
    a->Visit("Ywp", &Ywp);
    a->Visit("Yur", &Yur);
    a->Visit("Ypq", &Ypq);
    a->Visit("Zuw", &Zuw);
    a->Visit("Zuq", &Zuq);
    a->Visit("Zvp", &Zvp);
    a->Visit("Zrp", &Zrp);
    a->Visit("Muw", &Muw);
    a->Visit("Muq", &Muq);
    a->Visit("Mvp", &Mvp);
    a->Visit("Mrp", &Mrp);
    a->Visit("Nuv", &Nuv);
    a->Visit("Nwp", &Nwp);
    a->Visit("Nur", &Nur);
    a->Visit("Npq", &Npq);
    a->Visit("Yuudr", &Yuudr);
    a->Visit("Nuudr", &Nuudr);
    a->Visit("Zuuds", &Zuuds);
    a->Visit("Muuds", &Muuds);
    a->Visit("Xprop", &Xprop);
    a->Visit("Kprop", &Kprop);
  }
};

// The table of the vehicle carrying a payload of `fraction` of its dry mass, ballasted to the
// same trim and distributed like the vehicle's own mass: weight, buoyancy and the rigid-body
// inertias scale by 1 + fraction, while the hull's shape, and so added mass, drag, lift and
// fins, stays.
inline Remus100Coefficients WithPayload(Remus100Coefficients c, double fraction) {
  const double scale = 1.0 + fraction;
  c.W *= scale;
  c.B *= scale;
  c.Ixx *= scale;
  c.Iyy *= scale;
  c.Izz *= scale;
  return c;
}

}  // namespace auvsim
