#include "session/anchored_reference.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace snakesim {

AnchoredReference::AnchoredReference(std::unique_ptr<Reference> inner, const Eigen::Vector3d& anchor,
                                     double t_anchor)
    : inner_(std::move(inner)), anchor_(anchor), t_anchor_(t_anchor) {
  start_ = inner_->sample(0.).w;
}

std::unique_ptr<Reference> AnchoredReference::clone() const {
  std::unique_ptr<Reference> inner = inner_->clone();
  if (!inner) return nullptr;
  auto c = std::make_unique<AnchoredReference>(*this, std::move(inner));
  return c;
}

AnchoredReference::AnchoredReference(const AnchoredReference& o, std::unique_ptr<Reference> inner)
    : inner_(std::move(inner)), anchor_(o.anchor_), t_anchor_(o.t_anchor_), start_(o.start_) {}

RefSample AnchoredReference::sample(double t) {
  const RefSample s = inner_->sample(std::max(0., t - t_anchor_));
  const double dth = anchor_(2) - start_(2);
  const Eigen::Rotation2Dd R(dth);
  RefSample out;
  out.w.head<2>() = anchor_.head<2>() + R * (s.w.head<2>() - start_.head<2>());
  out.w(2) = s.w(2) + dth;
  out.wd.head<2>() = R * s.wd.head<2>();
  out.wd(2) = s.wd(2);
  return out;
}

}  // namespace snakesim
