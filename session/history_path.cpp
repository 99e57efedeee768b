#include "session/history_path.h"

#include <algorithm>
#include <cmath>

namespace snakesim {

void DecimatedPath::rebuild(const History& h, double t_from, double tol) {
  generation_ = h.generation;
  tol_ = tol;
  t_from_ = t_from;
  kt_.clear(), kx_.clear(), ky_.clear();
  start_ = 0;
  next_ = h.dropped + h.first_at_or_after(t_from);
  ++rebuilds_;
}

void DecimatedPath::update(const History& h, std::vector<double> History::*x, std::vector<double> History::*y,
                           double t_from, double t_to, double tol) {
  const bool retol =
      tol_ < 0. || (tol > 0. ? (tol > kRetolerance * tol_ || tol < tol_ / kRetolerance) : tol_ > 0.);
  if (h.generation != generation_ || retol || next_ < h.dropped || t_from < t_from_ - 1e-9 ||
      next_ > h.dropped + h.size())
    rebuild(h, t_from, std::max(0., tol));
  t_from_ = t_from;
  const std::vector<double>& hx = h.*x;
  const std::vector<double>& hy = h.*y;
  const double tol2 = tol_ * tol_;
  // Append the samples not seen yet, up to t_to (a scrubbed timeline shows the past: later ones wait).
  for (std::size_t i = next_ - h.dropped; i < h.size() && h.t[i] <= t_to; ++i, ++next_) {
    if (!std::isfinite(hx[i]) || !std::isfinite(hy[i])) continue;
    if (kx_.size() > start_) {
      const double dx = hx[i] - kx_.back(), dy = hy[i] - ky_.back();
      if (dx * dx + dy * dy <= tol2) continue;
    }
    kt_.push_back(h.t[i]), kx_.push_back(hx[i]), ky_.push_back(hy[i]);
  }
  // Drop what left the window; compact now and then (amortised O(1) per point).
  while (start_ < kt_.size() && kt_[start_] < t_from) ++start_;
  if (start_ > 1024 && start_ * 2 > kt_.size()) {
    for (auto* v : {&kt_, &kx_, &ky_}) v->erase(v->begin(), v->begin() + static_cast<long>(start_));
    start_ = 0;
  }
  // Kept points up to t_to (t_to may be earlier than the newest kept one after a scrub back).
  const std::size_t end = static_cast<std::size_t>(
      std::upper_bound(kt_.begin() + static_cast<long>(start_), kt_.end(), t_to) - kt_.begin());
  out_x_.assign(kx_.begin() + static_cast<long>(start_), kx_.begin() + static_cast<long>(end));
  out_y_.assign(ky_.begin() + static_cast<long>(start_), ky_.begin() + static_cast<long>(end));
  // And the newest sample at or before t_to, where the head is.
  const std::size_t last =
      static_cast<std::size_t>(std::upper_bound(h.t.begin(), h.t.end(), t_to) - h.t.begin());
  if (last > 0 && h.t[last - 1] >= t_from && std::isfinite(hx[last - 1]) && std::isfinite(hy[last - 1])) {
    out_x_.push_back(hx[last - 1]);
    out_y_.push_back(hy[last - 1]);
  }
}

}  // namespace snakesim
