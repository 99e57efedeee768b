#pragma once
// A path in the plane (the head path, the reference's) kept as a polyline decimated to the screen's
// resolution, incrementally, so that drawing it costs the same after an hour as after a minute:
//   sample p_k of the history is kept when ‖p_k − p_last‖ > tol, p_last the last kept one,
// with tol about a pixel in metres (the caller's plot scale). New history samples are appended as they
// come (each looked at once); the polyline is rebuilt from the history only when tol changes by more than
// a factor kRetolerance either way, the history restarts or drops samples not yet seen, or the window
// [t_from, t_to] reaches back before what is kept. Kept points older than t_from are dropped, so memory
// is bounded by the window too.
#include <cstddef>
#include <vector>

#include "session/history.h"

namespace snakesim {

class DecimatedPath {
 public:
  static constexpr double kRetolerance = 2.;

  // Brings the polyline up to date with history channels (x, y) (e.g. &History::x_h, &History::y_h) over
  // the samples with t in [t_from, t_to], decimated at tol [m] (≤ 0: every sample).
  void update(const History& h, std::vector<double> History::*x, std::vector<double> History::*y,
              double t_from, double t_to, double tol);

  // The polyline over [t_from, t_to] of the last update: the kept points, then the last sample at or
  // before t_to (so that the path reaches the head).
  const std::vector<double>& xs() const { return out_x_; }
  const std::vector<double>& ys() const { return out_y_; }
  std::size_t kept() const { return kx_.size() - start_; }  // kept points in the window
  double tolerance() const { return tol_; }
  long rebuilds() const { return rebuilds_; }  // full rebuilds so far (a test checks they stay rare)

 private:
  void rebuild(const History& h, double t_from, double tol);
  unsigned generation_ = ~0u;
  std::size_t next_ = 0;  // absolute index (History::dropped + i) of the next sample to look at
  double tol_ = -1., t_from_ = 0.;
  std::vector<double> kt_, kx_, ky_;  // kept points, oldest first, from start_
  std::size_t start_ = 0;
  std::vector<double> out_x_, out_y_;
  long rebuilds_ = 0;
};

}  // namespace snakesim
