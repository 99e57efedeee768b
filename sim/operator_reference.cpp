#include "sim/operator_reference.h"

#include <algorithm>
#include <cmath>

#include "sim/angles.h"

namespace snakesim {

void OperatorReference::update_target_command() {
  const Eigen::Vector2d d = target_ - w_.head<2>();
  const double dist = d.norm();
  const double err = dist > 1e-9 ? WrapAngle(std::atan2(d.y(), d.x()) - w_(2)) : 0.;
  cmd_.turn_rate = gains_.k_theta * err;
  cmd_.speed = std::min(gains_.max_speed, gains_.k_p * dist) * std::max(0., std::cos(err));
}

RefSample OperatorReference::sample(double t) {
  const double dt = t - t_;
  if (dt > 0.) {
    if (target_mode_) update_target_command();
    const double u = cmd_.speed, om = cmd_.turn_rate, th = w_(2);
    if (std::abs(om * dt) < 1e-9) {
      w_(0) += u * dt * std::cos(th);
      w_(1) += u * dt * std::sin(th);
    } else {
      w_(0) += u / om * (std::sin(th + om * dt) - std::sin(th));
      w_(1) -= u / om * (std::cos(th + om * dt) - std::cos(th));
    }
    w_(2) = th + om * dt;
    t_ = t;
  }
  RefSample r;
  r.w = w_;
  r.wd << cmd_.speed * std::cos(w_(2)), cmd_.speed * std::sin(w_(2)), cmd_.turn_rate;
  return r;
}

}  // namespace snakesim
