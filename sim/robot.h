#pragma once
// Robot and ground-friction parameters (paper Table I and Table II).
//
//   n links of length 2l, mass m, moment of inertia J about the centre (model.md "Bodies and frames").
//   Viscous friction on link i: F_i = −c_t (eᵀṗ_i) e − c_n (êᵀṗ_i) ê, torque −c_θ θ̇_i (Table I: c_x, c_y,
//   c_θ). Coulomb friction: F_i^c = −m g (μ_t sgn(eᵀṗ_i) e + μ_n sgn(êᵀṗ_i) ê) (paper Case 3, Table II), with
//   sgn(v) regularised as tanh(v / v_reg) so that both plants and the controller model stay smooth.

namespace snakesim {

struct RobotParams {
  int n = 10;              // number of links (Table I)
  double l = 0.06;         // half link length [m] (Table I: 2l = 0.12 m)
  double m = 0.182;        // link mass [kg] (Table I)
  double J = 2.2e-4;       // link moment of inertia [kg m²]: a uniform 0.182 kg, 0.12 m rod (model.md)
  double com_offset = 0.;  // centre of mass ahead of the geometric centre, along e [m]; plant only (Sec. VI)

  // Table I taken literally (J = 0.22 kg m², about 1000× a rod's); kept as a named variant.
  static RobotParams TableILiteral() {
    RobotParams p;
    p.J = 0.22;
    return p;
  }
  int joints() const { return n - 1; }
  double total_length() const { return 2. * l * n; }
};

struct FrictionParams {
  double c_t = 0.1;         // viscous, along the link [N s/m] (Table I c_x)
  double c_n = 10.;         // viscous, across the link [N s/m] (Table I c_y)
  double c_theta = 0.0014;  // viscous, link rotation [N m s] (Table I c_θ)
  double mu_t = 0.;         // Coulomb, along the link (Table II: 0)
  double mu_n = 0.;         // Coulomb, across the link (Table II: 0.15 in Case 3)
  double g = 9.81;          // gravity for the Coulomb normal force [m/s²]
  double v_reg = 5e-3;      // Coulomb regularisation velocity: sgn(v) ≈ tanh(v / v_reg) [m/s]

  // Paper Table II: the simulation model of Case 3.
  static FrictionParams TableII() {
    FrictionParams f;
    f.c_n = 8.0;
    f.mu_n = 0.15;
    return f;
  }
  bool has_coulomb() const { return mu_t != 0. || mu_n != 0.; }
};

}  // namespace snakesim
