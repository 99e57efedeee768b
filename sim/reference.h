#pragma once
// Head references w^r(t) = [x_h^r, y_h^r, θ_h^r]ᵀ with their analytic time derivative ẇ^r (paper Sec. III).
// Headings use the project convention (model.md): θ is the direction the head faces.
#include <Eigen/Core>
#include <memory>
#include <string>

namespace snakesim {

struct RefSample {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();   // [x_h^r, y_h^r, θ_h^r]
  Eigen::Vector3d wd = Eigen::Vector3d::Zero();  // ẇ^r
};

class Reference {
 public:
  virtual ~Reference() = default;
  // w^r and ẇ^r at time t. Called once per control step with non-decreasing t; a reference with state (the
  // operator's) integrates its commands here.
  virtual RefSample sample(double t) = 0;
  virtual std::string name() const = 0;
  // A copy that samples the same from here on (keyframes), or nullptr if it cannot be copied.
  virtual std::unique_ptr<Reference> clone() const { return nullptr; }
};

// A straight line from p0 along heading θ0 at speed v: w^r = [p0 + v t e(θ0), θ0].
class StraightReference : public Reference {
 public:
  StraightReference(Eigen::Vector2d p0, double theta0, double speed) : p0_(p0), theta0_(theta0), v_(speed) {}
  RefSample sample(double t) override;
  std::string name() const override { return "straight"; }
  std::unique_ptr<Reference> clone() const override { return std::make_unique<StraightReference>(*this); }

 private:
  Eigen::Vector2d p0_;
  double theta0_, v_;
};

}  // namespace snakesim
