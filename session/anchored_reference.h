#pragma once
// A scripted reference restarted at a given pose and time: the rigid motion A that takes the inner
// reference's start pose w(0) to the anchor pose w_a is applied to the whole trajectory,
//   w'(t) = A(w(t − t_a)),   A(p, θ) = (p_a + R(Δθ)(p − p_0), θ + Δθ),   Δθ = θ_a − θ_0,
//   ẇ'(t) = (R(Δθ) ṗ, θ̇).
// The app uses it to switch to a scripted reference (right turn, sine, ...) at the head's current pose.
#include <Eigen/Core>
#include <memory>

#include "sim/reference.h"

namespace snakesim {

class AnchoredReference : public Reference {
 public:
  AnchoredReference(std::unique_ptr<Reference> inner, const Eigen::Vector3d& anchor, double t_anchor);
  RefSample sample(double t) override;
  std::string name() const override { return inner_->name(); }
  std::unique_ptr<Reference> clone() const override;

 public:
  AnchoredReference(const AnchoredReference& o, std::unique_ptr<Reference> inner);  // clone()'s

 private:
  std::unique_ptr<Reference> inner_;
  Eigen::Vector3d anchor_;
  double t_anchor_;
  Eigen::Vector3d start_;  // w(0) of the inner reference
};

}  // namespace snakesim
