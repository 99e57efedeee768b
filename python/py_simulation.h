#pragma once
// The engine under snakesim.Simulation: one Session (session/session.h), driven through its requests
// (session/requests.h) as the window, the renderer and the soak drive theirs. Each request is applied as it
// is posted: a Python call always comes between two control steps. Plain C++ without Python; the bindings
// (snakesim_py.cpp) convert.
//
// Times: state() and reference() are at t, the time reached; the estimate and the torque are those of the
// last control step [t − T_c, t), i.e. the last trace row's (io/trace_csv.h).
#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "session/requests.h"
#include "session/session.h"
#include "sim/controller.h"

namespace snakesim::pyapi {

// Joint torques set from outside (snakesim.Env's torque actions, a learning-based controller): the torque
// set last is commanded at every control step until it is changed. The Simulation still zeroes failed joints
// and adds the scenario's torque noise, as it does to any controller's command.
class ExternalTorqueController : public Controller {
 public:
  explicit ExternalTorqueController(std::shared_ptr<const Eigen::VectorXd> tau) : tau_(std::move(tau)) {}
  const ControlOutput& compute(double, const State&, const RefSample&, const KnownFaults&) override {
    u_.tau = *tau_;
    return u_;
  }
  std::string name() const override { return "external_torque"; }

 private:
  std::shared_ptr<const Eigen::VectorXd> tau_;
  ControlOutput u_;
};

// Keyword arguments of Simulation.set_gains (sim/controller_gains.h); unset ones keep their value.
struct GainEdits {
  std::optional<std::vector<double>> K_w1, K_w2, K_phi;
  std::optional<double> alpha, v, T, torque_limit;  // torque_limit = ∞ removes the limit
};

class SimulationCore {
 public:
  // doc: the scenario's JSON document, parsed by ParseScenario with `source` naming it in messages (throws
  // InputError). external_torque: the scenario's controller is replaced by set_torque()'s torques.
  SimulationCore(nlohmann::json doc, std::string source, bool external_torque);

  const nlohmann::json& document() const { return doc_; }
  const std::string& source() const { return source_; }
  const Scenario& scenario() const { return session_.scenario(); }
  const Session& session() const { return session_; }
  bool external_torque() const { return external_ != nullptr; }
  int joints() const { return scenario().robot.n - 1; }

  // One control step; false once the run has diverged.
  bool step() { return session_.step(); }
  // Control steps until `duration` more seconds are simulated: the first step at or after t + duration
  // (batch/run.h's rule, so that run(d) from t = 0 takes the steps of `snakesim run` with duration d).
  // Stops early at a divergence. rows: if not null, the trace row of every step, TraceWidth(n) values each,
  // at rows + k * stride (stride >= 1, column-major: value c of row k at rows[c * stride + k]).
  long run(double duration, double* rows = nullptr, long stride = 0);
  // How many steps run(duration) would take (it stops early only at a divergence).
  long steps_for(double duration) const;

  void reset();
  void set_joint_failed(int joint, bool failed);  // 0-based (checked by the bindings)
  void set_gains(const GainEdits& e);
  // Through the operator reference; restart (or the first call, from a scripted reference) restarts it at
  // the head's pose now (UseOperator), else the command changes (SetOperatorCommand).
  void set_operator_command(double speed, double turn_rate, bool restart);
  void set_target(double x, double y);
  void set_torque(const Eigen::VectorXd& tau);
  // Writes dir/trace.csv and dir/metrics.json of the run so far (ExportSession). Throws on failure.
  void export_to(const std::string& dir);

  Eigen::Vector3d reference_now() const;  // w^r(t), from a copy of the reference (Session::preview)
  std::string metrics_json() const;       // metrics.json of the run so far

 private:
  std::vector<std::string> apply(Request r);
  void install_external();

  nlohmann::json doc_;
  std::string source_;
  nlohmann::json gain_edits_ = nlohmann::json::object();  // controller.{gains, serpenoid} set live
  Session session_;
  RequestQueue queue_;
  std::shared_ptr<Eigen::VectorXd> external_;  // the torque commanded in external mode, else null
};

}  // namespace snakesim::pyapi
