#include "py_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/input_error.h"
#include "io/metrics_json.h"
#include "io/scenario_file.h"
#include "io/trace_csv.h"

namespace snakesim::pyapi {

SimulationCore::SimulationCore(nlohmann::json doc, std::string source, bool external_torque)
    : doc_(std::move(doc)), source_(std::move(source)), session_(ParseScenario(doc_, source_), {}, SessionOptions::EveryStep()) {
  if (external_torque) {
    external_ = std::make_shared<Eigen::VectorXd>(Eigen::VectorXd::Zero(joints()));
    install_external();
  }
}

std::vector<std::string> SimulationCore::apply(Request r) {
  queue_.post(std::move(r));
  return ApplyRequests(session_, queue_);
}

void SimulationCore::install_external() {
  // Simulation::set_controller is the hook sim/ offers for another controller; a rebuild (reset) brings
  // back the scenario's, so it is installed again after each.
  session_.sim().set_controller(std::make_unique<ExternalTorqueController>(external_));
}

long SimulationCore::steps_for(double duration) const {
  const Simulation& s = session_.sim();
  const double dt = scenario().plant.dt;
  const double t_end = s.time() + duration - 0.5 * dt;
  const long p0 = std::lround(s.time() / dt);
  const long sub = s.substeps();
  auto reached = [&](long k) { return static_cast<double>(p0 + k * sub) * dt >= t_end; };
  long k = std::max(0L, static_cast<long>(std::ceil((t_end / dt - static_cast<double>(p0)) / sub)));
  while (!reached(k)) ++k;
  while (k > 0 && reached(k - 1)) --k;
  return k;
}

long SimulationCore::run(double duration, double* rows, long stride) {
  const double t_end = session_.sim().time() + duration - 0.5 * scenario().plant.dt;
  const long cap = rows ? stride : std::numeric_limits<long>::max();
  const int width = TraceWidth(scenario().robot.n);
  std::vector<double> row(rows ? width : 0);
  long k = 0;
  while (session_.sim().time() < t_end && k < cap) {
    if (!session_.step()) break;
    if (rows) {
      TraceValues(session_.sim().last_row(), row.data());
      for (int c = 0; c < width; ++c) rows[c * stride + k] = row[c];
    }
    ++k;
  }
  return k;
}

void SimulationCore::reset() {
  apply(ResetRun{});
  if (external_) install_external();
}

void SimulationCore::set_joint_failed(int joint, bool failed) { apply(SetJointFailed{joint, failed}); }

void SimulationCore::set_gains(const GainEdits& e) {
  if (external_)
    throw InputError("set_gains: this Simulation's torques come from set_torque (controller='external')");
  // The gains in force with the edits, then the Session's one validator (CheckGains, through the
  // SetGains request, as the window and scripts): the same rules and messages as every front end.
  ControllerGains g = session_.gains();
  auto vec = [&](const char* key, const std::optional<std::vector<double>>& v, long size, auto& out) {
    if (!v) return;
    if (static_cast<long>(v->size()) != size)
      throw InputError(source_ + ": set_gains: controller.gains." + key + " has " +
                       std::to_string(v->size()) + " entries, expected " + std::to_string(size));
    out = Eigen::Map<const Eigen::VectorXd>(v->data(), size);
  };
  vec("K_w1", e.K_w1, 3, g.K_w1);
  vec("K_w2", e.K_w2, 3, g.K_w2);
  Eigen::VectorXd k_phi = g.K_phi_for(scenario().robot.n);
  vec("K_phi", e.K_phi, joints(), k_phi);
  if (e.K_phi) g.K_phi = k_phi;
  if (e.torque_limit) g.torque_limit = *e.torque_limit;
  if (e.alpha) g.serpenoid.alpha = *e.alpha;
  if (e.v) g.serpenoid.v = *e.v;
  if (e.T) g.serpenoid.T = *e.T;
  const std::string refused = GainsRefused("");
  for (const std::string& m : apply(SetGains{g}))
    if (m.rfind(refused, 0) == 0) throw InputError(source_ + ": set_gains: " + m.substr(refused.size()));
}

void SimulationCore::set_operator_command(double speed, double turn_rate, bool restart) {
  const OperatorCommand c{speed, turn_rate};
  if (session_.operator_reference() && !restart)
    apply(SetOperatorCommand{c});
  else
    apply(UseOperator{c});
}

void SimulationCore::set_target(double x, double y) { apply(SetTarget{Eigen::Vector2d(x, y)}); }

void SimulationCore::set_torque(const Eigen::VectorXd& tau) {
  if (!external_)
    throw InputError(
        "set_torque: this Simulation runs the scenario's controller; create it with controller='external'");
  *external_ = tau;
}

void SimulationCore::export_to(const std::string& dir) {
  for (const std::string& m : apply(ExportSession{dir}))
    if (m.rfind("export failed", 0) == 0) throw InputError(m);
}

Eigen::Vector3d SimulationCore::reference_now() const { return session_.preview(0., 2).front(); }

std::string SimulationCore::metrics_json() const { return MetricsJson(session_.metrics(), scenario()); }

}  // namespace snakesim::pyapi
