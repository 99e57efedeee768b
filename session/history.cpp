#include "session/history.h"

#include <algorithm>
#include <cmath>

#include "sim/angles.h"

namespace snakesim {

void History::clear(int joints) {
  for (auto* v :
       {&t, &x_h, &y_h, &theta_h, &xr, &yr, &thetar, &e_pos, &e_theta, &V, &tau_norm, &theta_hw, &thetarw})
    v->clear();
  tau.assign(std::max(0, joints), {});
  next_t_ = -1e300;
  dropped = 0;
  ++generation;
}

void History::add(const TraceRow& row) {
  if (row.t < next_t_ - 1e-12) return;
  next_t_ = row.t + sample_period;
  if (size() >= capacity) drop_oldest(capacity / 2);
  const double x = row.x.q(0), y = row.x.q(1), th = row.x.q(2);
  t.push_back(row.t);
  x_h.push_back(x);
  y_h.push_back(y);
  theta_h.push_back(th);
  xr.push_back(row.ref.w(0));
  yr.push_back(row.ref.w(1));
  thetar.push_back(row.ref.w(2));
  e_pos.push_back(std::hypot(row.ref.w(0) - x, row.ref.w(1) - y));
  e_theta.push_back(WrapAngle(row.ref.w(2) - th));
  // θ_h^r wrapped, and θ_h on its branch (θ_h^r wrapped − e_θ: the plotted gap is the heading error, never
  // 2π); a wrap breaks the line (NaN) rather than draw a jump of 2π.
  auto shown = [](double ref, double h) { return WrapAngle(ref) - WrapAngle(ref - h); };
  auto wrapped = [](std::vector<double>& w, double v, double before) {
    w.push_back(!w.empty() && std::abs(v - before) > M_PI ? std::nan("") : v);
  };
  const bool first = thetar.size() < 2;
  const double ref_before = first ? row.ref.w(2) : thetar[thetar.size() - 2];
  const double th_before = first ? th : theta_h[theta_h.size() - 2];
  wrapped(theta_hw, shown(row.ref.w(2), th), shown(ref_before, th_before));
  wrapped(thetarw, WrapAngle(row.ref.w(2)), WrapAngle(ref_before));
  V.push_back(row.V);
  tau_norm.push_back(row.tau_norm);
  for (std::size_t j = 0; j < tau.size(); ++j)
    tau[j].push_back(static_cast<Eigen::Index>(j) < row.tau.size() ? row.tau(j) : 0.);
}

std::size_t History::first_at_or_after(double t0) const {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t0) - t.begin());
}

void History::truncate_from(double t0) {
  const std::size_t keep = first_at_or_after(t0 - 1e-12);
  auto cut = [keep](std::vector<double>& v) { v.resize(std::min(v.size(), keep)); };
  for (auto* v :
       {&t, &x_h, &y_h, &theta_h, &xr, &yr, &thetar, &e_pos, &e_theta, &V, &tau_norm, &theta_hw, &thetarw})
    cut(*v);
  for (auto& v : tau) cut(v);
  next_t_ = t.empty() ? -1e300 : t.back() + sample_period;
  ++generation;  // what follows the history incrementally (session/history_path.h) starts again
}

void History::drop_oldest(std::size_t count) {
  count = std::min(count, size());
  auto drop = [count](std::vector<double>& v) { v.erase(v.begin(), v.begin() + static_cast<long>(count)); };
  for (auto* v :
       {&t, &x_h, &y_h, &theta_h, &xr, &yr, &thetar, &e_pos, &e_theta, &V, &tau_norm, &theta_hw, &thetarw})
    drop(*v);
  for (auto& v : tau) drop(v);
  dropped += count;
}

}  // namespace snakesim
