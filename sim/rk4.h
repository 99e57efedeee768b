#pragma once
// Classic fourth-order Runge-Kutta, the one home of its stages (ModelPlant's step, the EKF's prior mean and
// its transition Jacobian all call these):
//   k1 = F(x),  k2 = F(x + ½h k1),  k3 = F(x + ½h k2),  k4 = F(x + h k3)      (the stages)
//   x⁺ = x + h/6 (k1 + 2 k2 + 2 k3 + k4)                                       (the step)
// F is any callable `void(const Eigen::VectorXd& at, Eigen::VectorXd& out)`; the storage is the caller's, so
// a step allocates nothing once it is sized.
#include <Eigen/Core>

namespace snakesim {

struct Rk4Stages {
  Eigen::VectorXd k2, k3, k4;
  Eigen::VectorXd stage;  // the point F is evaluated at
};

// k2, k3, k4 into s, given k1 = F(x). x must not be s.stage.
template <class F>
void Rk4StagesInto(F&& eval, const Eigen::VectorXd& x, double h, const Eigen::VectorXd& k1, Rk4Stages& s) {
  s.stage = x + 0.5 * h * k1;
  eval(s.stage, s.k2);
  s.stage = x + 0.5 * h * s.k2;
  eval(s.stage, s.k3);
  s.stage = x + h * s.k3;
  eval(s.stage, s.k4);
}

// x ← x + h/6 (k1 + 2 k2 + 2 k3 + k4).
inline void Rk4Advance(Eigen::VectorXd& x, double h, const Eigen::VectorXd& k1, const Rk4Stages& s) {
  x += (h / 6.) * (k1 + 2. * s.k2 + 2. * s.k3 + s.k4);
}

// One whole step of x under F, k1 into k1.
template <class F>
void Rk4StepInPlace(F&& eval, Eigen::VectorXd& x, double h, Eigen::VectorXd& k1, Rk4Stages& s) {
  eval(x, k1);
  Rk4StagesInto(eval, x, h, k1, s);
  Rk4Advance(x, h, k1, s);
}

}  // namespace snakesim
