#pragma once
// The controller interface: from the time, the state estimate, the head reference and what it is told of the
// joints' faults (sim/known_faults.h) to a joint-torque command for the next control period.
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "sim/controller_gains.h"
#include "sim/known_faults.h"
#include "sim/reference.h"
#include "sim/state.h"

namespace snakesim {

struct ControlOutput {
  Eigen::VectorXd tau;  // commanded joint torques [N m], n−1; 0 on joints known to be free or locked
  double V = std::numeric_limits<double>::quiet_NaN();  // cost V (paper eq. 9), NaN where not defined
};

class Controller {
 public:
  virtual ~Controller() = default;
  // The command for the next control period: the controller's own storage, valid until the next call
  // (returned by reference so that the per-step path allocates nothing).
  virtual const ControlOutput& compute(double t, const State& x, const RefSample& ref,
                                       const KnownFaults& known) = 0;
  virtual std::string name() const = 0;
  // The gains in use, or nullopt for a controller without gains (the gait): what the Session asks.
  virtual std::optional<ControllerGains> gains() const { return std::nullopt; }
  // Live tuning, the one way to change gains (the Session's set_gains calls it): they take effect at the
  // next compute(). Controllers without gains ignore it.
  virtual void set_gains(const ControllerGains&) {}
  // A copy that computes the same bits from here on (keyframes, sim/simulation.h), or nullptr if this
  // controller cannot be copied.
  virtual std::unique_ptr<Controller> clone() const { return nullptr; }
};

}  // namespace snakesim
