#pragma once
#include <memory>
// The paper's head references and two simple ones, each with its analytic ẇʳ (sim/reference.h has the
// interface and the straight line; sim/operator_reference.h the operator's). Positions are offsets from
// `origin` (the paper starts at the origin). Headings follow the project convention (model.md): the paper's
// Section V angles get π added; its Section VI reference (eq. 21) already faces forward.
//
// Right turn (paper eq. 16, speed u = 0.1 m/s, turn at t_c = 50 s):
//   wʳ = [−u t, 0, π]ᵀ                       (t < t_c)
//   wʳ = [−u t_c, u (t − t_c), π/2]ᵀ         (t ≥ t_c)
//   ẇʳ = [−u, 0, 0]ᵀ before, [0, u, 0]ᵀ from t_c on: at the jump, the one-sided derivative from the right.
// Sine (paper eq. 17, v_x = 0.05 m/s by default), heading used as printed (model.md, not the path tangent):
//   wʳ = [−v_x t, 0.6 sin(2v_x t), arctan(−0.6 cos(2v_x t)) + π]ᵀ
//   ẇʳ = [−v_x, 1.2 v_x cos(2v_x t), 1.2 v_x sin(2v_x t) / (1 + 0.36 cos²(2v_x t))]ᵀ
// Section VI sine (paper eq. 21, v_x = 0.15 m/s, L = 2nl, b = v_x/3), used as printed (no π):
//   wʳ = [v_x t, −L sin(bt), arctan(−(bL/v_x) cos(bt))]ᵀ
//   ẇʳ = [v_x, −bL cos(bt), c b sin(bt) / (1 + c² cos²(bt))]ᵀ,  c = bL/v_x
// Circle of radius R at speed u from heading θ0, turning left (d = +1) or right (d = −1), ω = d u / R:
//   wʳ = [p0 + (u/ω)(sin(θ0 + ωt) − sin θ0), (u/ω)(cos θ0 − cos(θ0 + ωt)), θ0 + ωt]ᵀ
//   ẇʳ = [u cos(θ0 + ωt), u sin(θ0 + ωt), ω]ᵀ
#include <Eigen/Core>

#include "sim/reference.h"

namespace snakesim {

class RightTurnReference : public Reference {
 public:
  explicit RightTurnReference(Eigen::Vector2d origin = Eigen::Vector2d::Zero(), double speed = 0.1,
                              double turn_time = 50.)
      : origin_(origin), u_(speed), t_c_(turn_time) {}
  RefSample sample(double t) override;
  std::string name() const override { return "right_turn"; }
  std::unique_ptr<Reference> clone() const override { return std::make_unique<RightTurnReference>(*this); }

 private:
  Eigen::Vector2d origin_;
  double u_, t_c_;
};

class SineReference : public Reference {
 public:
  explicit SineReference(Eigen::Vector2d origin = Eigen::Vector2d::Zero(), double vx = 0.05)
      : origin_(origin), vx_(vx) {}
  RefSample sample(double t) override;
  std::string name() const override { return "sine"; }
  std::unique_ptr<Reference> clone() const override { return std::make_unique<SineReference>(*this); }

 private:
  Eigen::Vector2d origin_;
  double vx_;
};

class SineSec6Reference : public Reference {
 public:
  SineSec6Reference(Eigen::Vector2d origin, double vx, double L, double b)
      : origin_(origin), vx_(vx), L_(L), b_(b) {}
  RefSample sample(double t) override;
  std::string name() const override { return "sine_sec6"; }
  std::unique_ptr<Reference> clone() const override { return std::make_unique<SineSec6Reference>(*this); }

 private:
  Eigen::Vector2d origin_;
  double vx_, L_, b_;
};

class CircleReference : public Reference {
 public:
  // direction: +1 turns left (counter-clockwise), −1 right.
  CircleReference(Eigen::Vector2d origin, double heading, double radius, double speed, int direction)
      : origin_(origin), theta0_(heading), R_(radius), u_(speed), d_(direction >= 0 ? 1 : -1) {}
  RefSample sample(double t) override;
  std::string name() const override { return "circle"; }
  std::unique_ptr<Reference> clone() const override { return std::make_unique<CircleReference>(*this); }

 private:
  Eigen::Vector2d origin_;
  double theta0_, R_, u_;
  int d_;
};

}  // namespace snakesim
