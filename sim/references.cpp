#include "sim/references.h"

#include <cmath>

namespace snakesim {

RefSample RightTurnReference::sample(double t) {
  RefSample r;
  if (t < t_c_) {
    r.w << origin_.x() - u_ * t, origin_.y(), M_PI;
    r.wd << -u_, 0., 0.;
  } else {
    r.w << origin_.x() - u_ * t_c_, origin_.y() + u_ * (t - t_c_), M_PI / 2.;
    r.wd << 0., u_, 0.;
  }
  return r;
}

RefSample SineReference::sample(double t) {
  const double a = 2. * vx_ * t, c = std::cos(a), s = std::sin(a);
  RefSample r;
  r.w << origin_.x() - vx_ * t, origin_.y() + 0.6 * s, std::atan(-0.6 * c) + M_PI;
  r.wd << -vx_, 1.2 * vx_ * c, 1.2 * vx_ * s / (1. + 0.36 * c * c);
  return r;
}

RefSample SineSec6Reference::sample(double t) {
  const double c = std::cos(b_ * t), s = std::sin(b_ * t), k = b_ * L_ / vx_;
  RefSample r;
  r.w << origin_.x() + vx_ * t, origin_.y() - L_ * s, std::atan(-k * c);
  r.wd << vx_, -b_ * L_ * c, k * b_ * s / (1. + k * k * c * c);
  return r;
}

RefSample CircleReference::sample(double t) {
  const double om = d_ * u_ / R_, th = theta0_ + om * t;
  RefSample r;
  // u/ω = d R: no division, and a standing reference (u = 0) stays at the origin.
  r.w << origin_.x() + d_ * R_ * (std::sin(th) - std::sin(theta0_)),
      origin_.y() + d_ * R_ * (std::cos(theta0_) - std::cos(th)), th;
  r.wd << u_ * std::cos(th), u_ * std::sin(th), om;
  return r;
}

}  // namespace snakesim
