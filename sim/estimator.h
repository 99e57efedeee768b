#pragma once
#include <memory>
// The estimator interface: from the measurement (position-level q, paper Sec. V) and the torque commanded
// over the last control period to an estimate of η = [q; q̇]. `TruthEstimator` passes the true state on.
#include <Eigen/Core>
#include <string>

#include "sim/known_faults.h"
#include "sim/state.h"

namespace snakesim {

struct Measurement {
  Eigen::VectorXd q;  // measured q (noisy, and as a faulty sensor reads it: sim/failures.h)
  // What the estimator is told of the joints (sim/known_faults.h): known.sensor_dropped, the φ_i not to be
  // used (a free joint's angle is lost, paper Sec. IV; a locked joint's is still measured), and the locks,
  // whose reaction the EKF's model adds (sim/ekf.h). Empty masks: nothing dropped, nothing locked.
  KnownFaults known;
  bool measured(int joint) const { return !known.is_dropped(joint); }
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual void reset(const State& x0) = 0;
  // tau_prev: the torque commanded over the period that just ended; truth: the plant's state, which only a
  // truth estimator may read. The estimate is the estimator's (or truth itself), valid until the next call;
  // returned by reference so that the per-step path copies it into the caller's storage without allocating.
  virtual const State& update(double t, const Eigen::VectorXd& tau_prev, const Measurement& y,
                              const State& truth) = 0;
  virtual std::string name() const = 0;
  // "" while the estimate is usable, else why not (e.g. a covariance that lost positive definiteness); the
  // Simulation stops the run as diverged with this message.
  virtual std::string failure() const { return ""; }
  // A copy that estimates the same bits from here on (keyframes), or nullptr if it cannot be copied.
  virtual std::unique_ptr<Estimator> clone() const { return nullptr; }
};

class TruthEstimator : public Estimator {
 public:
  void reset(const State&) override {}
  const State& update(double, const Eigen::VectorXd&, const Measurement&, const State& truth) override {
    return truth;
  }
  std::string name() const override { return "truth"; }
  std::unique_ptr<Estimator> clone() const override { return std::make_unique<TruthEstimator>(*this); }
};

}  // namespace snakesim
