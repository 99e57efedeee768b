#pragma once
// The run loop. One control step, in a fixed order (docs/architecture.md, "One control step"):
//   reference w^r(t) → estimate η̂ → control τ → plant (control_period / dt plant steps) → measure → log.
// The row logged for a control step holds the true state at its start time t, the estimate and the
// reference used, and the torque actually applied during [t, t + T_c) (mean over the plant steps).
// Requests from outside (fail a joint, ...) are applied between control steps, never mid-step.
// Noise (Scenario::noise, paper Sec. V): the measurement y = q + v is drawn before the estimate, the torque
// noise w after the control, from one generator seeded with Scenario::seed (recreated by reset()); the plant
// receives τ + w held over the control period, the estimator is told the commanded τ.
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sim/controller.h"
#include "sim/diagnosis.h"
#include "sim/estimator.h"
#include "sim/failures.h"
#include "sim/joint_mask.h"
#include "sim/known_faults.h"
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
  JointMask failed;         // joints with an active failure (any mode) at t
  std::vector<int> fault;   // per joint: 0 healthy, else FaultCode (1 + FailureMode): the trace's failed_i
  Eigen::VectorXd y_phi;    // the measured joint angles y_i the estimator got (NaN where dropped)
  // What the controller and the estimator were told, per joint: free or locked (sim/diagnosis_options.h: the
  // true failures with the oracle, the detector's declarations with `residual`, none with `none`).
  JointMask known;
  std::vector<int> known_mode;  // per joint: 0, or the FaultCode of the mode told (free, locked)
  DiagnosisState diagnosis_state = DiagnosisState::kNominal;
  Eigen::VectorXd hypothesis_p;  // the detector's probabilities (HypothesisColumns); empty unless residual
  double detector_statistic = std::numeric_limits<double>::quiet_NaN();  // max_j g_j (residual), else NaN
  Eigen::VectorXd contact_force;  // n: mean over [t, t + T_c) of ‖contact force‖ on each link [N] (world.h)
};

// A joint's fault as a number (the trace's failed_i): 0 healthy, 1 free (the paper's, so that a free-only
// run's trace is unchanged), 2 locked, 3 weak, 4 intermittent, 5 sensor_frozen, 6 sensor_bias.
inline int FaultCode(FailureMode m) { return 1 + static_cast<int>(m); }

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
  // The measurement the estimator got in the last step (y = q + noise; phi_measured as it was then).
  const Measurement& last_measurement() const { return y_; }
  bool diverged() const { return !divergence_.empty(); }
  const std::string& divergence_message() const { return divergence_; }
  // Joints with an active failure of any mode (the truth), and the mode of joint j's (nullopt: healthy;
  // a released lock is free from its release on).
  const JointMask& failed() const { return failed_; }
  std::optional<FailureMode> fault_mode(int joint) const;
  // What the plant does at each joint now, and what the controller and the estimator were told.
  const JointConditions& joint_conditions() const { return conditions_; }
  const KnownFaults& known_faults() const { return known_; }
  // The residual fault detector (null unless diagnosis.detector is residual) and the joints it (or a status
  // word) declared free.
  const ResidualDetector* detector() const { return detector_.get(); }
  const JointMask& declared() const { return declared_; }

  // Requests, applied at the next control step: force joint i (0-based) failed (free) or active, overriding
  // the scenario's failure schedule from now on.
  void set_joint_failed(int joint, bool failed);
  // Fail joint i with a mode from the next control step on (f.joint and f.at are set here: now; f.until is
  // kept), overriding the scenario's schedule. "" or what is wrong with f (ValidateFailure).
  std::string set_joint_failure(int joint, FailureSpec f);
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
  // The faults at t_: the active entry of each joint, the plant's joint conditions (with the lock angles and
  // frozen readings captured when a fault starts), and what the controller is told (known_faults_at).
  void update_failures();
  // The plant's obstacles follow their times (only with timed ones: AnyTimedObstacle).
  void update_obstacles();
  // What the controller and the estimator are told at t_, from the faults now (the one seam a fault detector
  // replaces): today an oracle, told at `at` with the true mode. free → free; locked → locked at its angle;
  // weak → nothing (the controller does not know the scale); intermittent → free in its free phase; sensor
  // faults → nothing (the estimator uses the reading as given).
  void known_faults_at(KnownFaults& known) const;
  // A failure entry as an index a snapshot can hold, and back (simulation.cpp).
  int fault_index(const FailureSpec* f) const;
  const FailureSpec* fault_at(int k) const;
  // The measurement y of q at t_ (noise and the sensor faults), into y_.
  void measure();
  // The parts of step(), in its order: diagnose after the estimate; the actuator command from the control;
  // the plant's substeps (returns a drag's work); the trace row.
  void diagnose();
  void actuator_command(const ControlOutput& u, const State& xhat);
  double step_plant();
  void log_row(const RefSample& ref, const State& xhat, const ControlOutput& u, const Measurement& y);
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
  // Per joint: −1 follow the schedule, 0 healthy, 1 failed as override_spec_[j].
  std::vector<int> override_;
  std::vector<FailureSpec> override_spec_;
  std::vector<const FailureSpec*> active_;     // per joint: the active entry now, or null
  std::vector<JointFaultNow> now_;             // per joint: what it does now
  JointConditions conditions_;                 // the plant's, now
  JointConditions next_conditions_;            // update_failures()' storage
  KnownFaults known_;                          // the controller's and the estimator's, now
  std::vector<const FailureSpec*> locked_by_;  // the entry whose lock angle lock_angle_ holds (or null)
  std::vector<const FailureSpec*> frozen_by_;  // the entry whose frozen reading frozen_ holds (or null)
  Eigen::VectorXd frozen_;                     // a frozen sensor's reading [rad]
  // diagnosis.detector = residual: the detector, the joints it or a status word declared (their power
  // cut: cut_off), which of them as locked (with the angle the hypothesis' mean had then; told to the
  // controller and the filter with on_detect adapt, else free), the actuators' status words over the last
  // control step (diagnosis.status_words), and the joints declared through their word (taken back when it
  // clears).
  std::unique_ptr<ResidualDetector> detector_;
  JointMask declared_;
  JointMask declared_locked_;
  Eigen::VectorXd declared_angle_;
  JointMask status_;
  JointMask by_status_;
  bool cut_off(int j) const { return detector_ && declared_[static_cast<size_t>(j)]; }
  TraceRow last_;
  // step()'s storage, kept so that a step allocates nothing once sized (measurement, estimate, control
  // output, actuator command, applied torque).
  Measurement y_;
  State xhat_;
  ControlOutput u_;
  ActuatorCommand cmd_;
  Eigen::VectorXd applied_;
  std::string divergence_;
  double kinetic_ = 0.;                  // T at t (sim/energy.h)
  double unexplained_ = 0.;              // leaky sum of the energy gained beyond the torques' work [J]
  double reference_energy_ = 0.;         // T_ref: leaky running max of T before each step [J]
  std::vector<char> obstacles_present_;  // which of scenario_'s obstacles the plant has (timed worlds)
  bool timed_obstacles_ = false;
  std::mt19937_64 rng_;  // both noise streams, from scenario_.seed
  std::normal_distribution<double> normal_;
};

}  // namespace snakesim
