#include "sim/reference.h"

#include <cmath>

namespace snakesim {

RefSample StraightReference::sample(double t) {
  const Eigen::Vector2d e(std::cos(theta0_), std::sin(theta0_));
  RefSample r;
  r.w << p0_ + v_ * t * e, theta0_;
  r.wd << v_ * e, 0.;
  return r;
}

}  // namespace snakesim
