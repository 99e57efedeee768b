#pragma once
// The run loop. One control step, in a fixed order (style.md):
//   reference w^r(t) → estimate η̂ → control τ → plant (control_period / dt plant steps) → measure → log.
// The row logged for a control step holds the true state at its start time t, the estimate and the
// reference used, and the torque actually applied during [t, t + T_c) (mean over the plant steps).
// Requests from outside (fail a joint, ...) are applied between control steps, never mid-step.
// Noise (Scenario::noise, paper Sec. V): the measurement y = q + v is drawn before the estimate, the torque
// noise w after the control, from one generator seeded with Scenario::seed (recreated by reset()); the plant
// receives τ + w held over the control period, the estimator is told the commanded τ.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sim/controller.h"
#include "sim/estimator.h"
#include "sim/joint_mask.h"
#include "sim/plant.h"
#include "sim/reference.h"
#include "sim/scenario.h"

namespace snakesim {

class SnakeModel;
struct SimulationSnapshot;

struct TraceRow {
  double t = 0.;
  State x;                  // true state at t
  State estimate;           // what the controller saw
  RefSample ref;            // w^r(t), ẇ^r(t)
  Eigen::VectorXd tau;      // applied joint torque over [t, t + T_c)
  Eigen::VectorXd tau_cmd;  // commanded joint torque
  double V = 0.;            // cost (paper eq. 9); NaN for controllers without one
  double tau_norm = 0.;     // ‖τ‖ of the applied torque
  JointMask failed;
  Eigen::VectorXd contact_force;  // n: mean over [t, t + T_c) of ‖contact force‖ on each link [N] (world.h)
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);
  ~Simulation();

  // Back to t = 0 with the scenario's initial state (requests and overrides cleared).
  void reset();
  // One control step. Returns false once the run has diverged (the step is then not taken).
  bool step();

  double time() const { return t_; }
  long steps() const { return steps_; }
  const Scenario& scenario() const { return scenario_; }
  const State& true_state() const { return x_; }
  const TraceRow& last_row() const { return last_; }
  bool diverged() const { return !divergence_.empty(); }
  const std::string& divergence_message() const { return divergence_; }
  const JointMask& failed() const { return failed_; }

  // Requests, applied at the next control step: force joint i (0-based) failed or active, overriding the
  // scenario's failure schedule from now on.
  void set_joint_failed(int joint, bool failed);
  // The control period, owned here: Scenario::control_period at reset(), or a live change from the next
  // control step on, snapped to a whole number of plant steps (ControlSubsteps, sim/scenario.h; <= 0: the
  // plant step). reset() goes back to the scenario's.
  void set_control_period(double period);
  double control_period() const { return substeps_ * scenario_.plant.dt; }
  // Plant steps per control step (the torque is held over them).
  int substeps() const { return substeps_; }

  // The world's obstacles from now on, each present over its [from, until) (sim/world.h): the plant gets
  // those present now at once, and the others when the run reaches their times. "" or why not (the model
  // plant has no contacts; a bad shape or time: ValidateWorld).
  std::string set_obstacles(const std::vector<Obstacle>& obstacles);

  Plant& plant() { return *plant_; }
  Controller& controller() { return *controller_; }
  Reference& reference() { return *reference_; }
  Estimator& estimator() { return *estimator_; }
  void set_reference(std::unique_ptr<Reference> r) { reference_ = std::move(r); }
  void set_controller(std::unique_ptr<Controller> c) { controller_ = std::move(c); }

  // A keyframe: everything step() reads (the plant's full state, copies of the controller, estimator and
  // reference, the noise generator, the time, the failure overrides, the energy check's sums), so that
  // restore() continues to the same bits as this run would. nullptr when one of the parts cannot be
  // copied (Plant::snapshot, Controller/Estimator/Reference::clone return nullptr).
  std::shared_ptr<const SimulationSnapshot> snapshot() const;
  // This Simulation becomes the one the snapshot was taken of (the snapshot stays usable).
  void restore(const SimulationSnapshot& s);

 private:
  void update_failures();
  // The plant's obstacles follow their times (only with timed ones: AnyTimedObstacle).
  void update_obstacles();
  std::string check_finite(const State& x, const Eigen::VectorXd& tau) const;
  // "" or the divergence message when the last step gained more kinetic energy than its torques did work
  // (sim/energy.h).
  std::string check_energy(double work);
  double gaussian(double sigma);  // one N(0, σ²) draw from rng_ (no draw when σ = 0)

  Scenario scenario_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Reference> reference_;
  std::unique_ptr<Estimator> estimator_;
  std::unique_ptr<SnakeModel> servo_model_;  // the controller's model, for servo speed commands
  int substeps_ = 1;
  double t_ = 0.;
  long steps_ = 0;
  long plant_steps_ = 0;
  State x_;
  Eigen::VectorXd tau_prev_;
  JointMask failed_;
  std::vector<int> override_;  // −1: follow the schedule, 0: active, 1: failed
  TraceRow last_;
  // step()'s storage, kept so that a step allocates nothing once sized (measurement, estimate, control
  // output, actuator command, applied torque).
  Measurement y_;
  State xhat_;
  ControlOutput u_;
  ActuatorCommand cmd_;
  Eigen::VectorXd applied_;
  std::string divergence_;
  double kinetic_ = 0.;           // T at t (sim/energy.h)
  double unexplained_ = 0.;       // leaky sum of the energy gained beyond the torques' work [J]
  double reference_energy_ = 0.;  // T_ref: leaky running max of T before each step [J]
  std::vector<char> obstacles_present_;  // which of scenario_'s obstacles the plant has (timed worlds)
  bool timed_obstacles_ = false;
  std::mt19937_64 rng_;           // both noise streams, from scenario_.seed
  std::normal_distribution<double> normal_;
};

}  // namespace snakesim
