#pragma once
#include <memory>
// Line-of-sight (LOS) path following with a lateral-undulation gait and joint PD control: the standard
// controller for planar snake robots with anisotropic ground friction, from
//   [L13] P. Liljebäck, K. Y. Pettersen, Ø. Stavdahl, J. T. Gravdahl, "Snake Robots: Modelling,
//         Mechatronics, and Control", Springer 2013, ch. 8 (path following on flat surfaces);
//   [L12] P. Liljebäck, I. U. Haugstuen, K. Y. Pettersen, "Path following control of planar snake robots
//         using a cascaded approach", IEEE Trans. Control Syst. Technol. 20(1), 2012.
// In this project's conventions (docs/model.md: link 1 is the head, φ_i = θ_{i+1} − θ_i):
//
//   gait (lateral undulation [L13, L12]):   φ_ref,i = α sin(ψ − i δ) + φ_0,   ψ̇ = ω_eff,  i = 1..n−1
//       (the sources write α sin(ω t + (i−1)δ) + φ_0 with their own link numbering; here the phase falls
//        with i so that the body wave runs from the head to the tail, and starts at −iδ so that with the
//        defaults φ_ref(0) is the project's serpenoid shape α sin(−2πT i/n), sim/serpenoid.h)
//   joint control:   τ_i = k_p (φ_ref,i − φ_i) + k_d (φ̇_ref,i − φ̇_i),   φ̇_ref,i = α ω_eff cos(ψ − i δ)
//       ([L13] linearises the joint dynamics first and feeds φ̈_ref forward; this is the plain PD form
//        of the same loop, as in sim/gait_controller.h); τ_i = 0 on a failed joint.
//   LOS guidance [L13, L12]:   θ_ref = ψ_p − arctan(p_y / Δ)
//       ψ_p: the direction of the path's tangent, p_y: the cross-track error of the controlled point (the
//       centre of mass p̄ = (1/n) Σ p_i by default, as in the sources, or the head) in the path frame
//       (positive to the left of the path), Δ > 0 the look-ahead distance.
//   heading control [L13]:   φ_0 = k_θ (θ̄ − θ_ref), wrapped, |φ_0| ≤ φ_0,max,   θ̄ = (1/n) Σ θ_i
//       (the proportional heading law; [L12]'s cascaded law adds terms of its simplified model, which this
//        project does not have). Sign: with φ_i = θ_{i+1} − θ_i a positive offset bends the body so that it
//        turns clockwise as it crawls forward, so θ̄ > θ_ref needs φ_0 > 0.
//
// The path (this project's choice, docs/model.md "Baseline controllers"): the scenario's head reference
// wʳ(t) read as a path, at the closest-in-time point pʳ(t) with tangent ψ_p = atan2(ẏʳ, ẋʳ) (the
// reference's heading when it stands still). p_y = ê(ψ_p)·(p − pʳ(t)). This needs no search and follows
// every reference, the operator's too; where the path turns (the right turn at 50 s) the point moves to the
// new leg at the reference's time, not when the robot reaches the corner.
// Along-track regulation (not in [L13, L12], which leave the forward speed to the gait; added because the
// project's references are trajectories with a timing): e_s = e(ψ_p)·(pʳ(t) − p_h) > 0 when the head lags,
//   ω_eff = ω · clamp(1 + k_s e_s, 0, ω_max_ratio),
// so a lagging robot undulates faster; k_s = 0 gives the sources' pure path following.
#include <Eigen/Core>
#include <limits>

#include "sim/controller.h"
#include "sim/robot.h"

namespace snakesim {

enum class LosPoint { kCentreOfMass, kHead };

struct LosOptions {
  double alpha = M_PI / 6.;  // gait amplitude α [rad] (the paper's serpenoid, Sec. V)
  double omega = 2.;         // gait frequency ω [rad/s] (the paper's v, Sec. V)
  double delta = std::numeric_limits<double>::quiet_NaN();  // phase between joints δ [rad]; NaN: 3π/n
                                                            // (2πT/n with the paper's T = 1.5)
  double kp = 2.;                                           // joint PD [N m/rad] (as GaitOptions)
  double kd = 0.05;  // [N m s/rad]; the held-torque loop needs kd·dt·λ_max(EᵀH⁻¹E) < 2 (gait_controller.h)
  double k_theta = 0.5;         // heading gain k_θ [rad/rad]
  double lookahead = 1.2;       // Δ [m] (one body length of the paper's robot)
  double phi0_max = 0.3;        // |φ_0| cap [rad]
  double speed_gain = 2.;       // k_s [1/m]; 0: pure path following
  double omega_max_ratio = 3.;  // ω_eff ≤ ω_max_ratio · ω
  LosPoint point = LosPoint::kCentreOfMass;
  double torque_limit = std::numeric_limits<double>::infinity();  // |τ_i| cap [N m]; ∞ = none
};

class LosPathFollowingController : public Controller {
 public:
  LosPathFollowingController(const RobotParams& robot, const LosOptions& options = {});

  const ControlOutput& compute(double t, const State& x, const RefSample& ref,
                               const KnownFaults& known) override;
  std::string name() const override { return "los_path_following"; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<LosPathFollowingController>(*this); }

  // What the last compute() used, for tests and traces.
  double cross_track_error() const { return p_y_; }
  double along_track_error() const { return e_s_; }
  double heading_reference() const { return theta_ref_; }
  double mean_heading() const { return theta_bar_; }
  double phi0() const { return phi0_; }
  double omega_eff() const { return omega_eff_; }
  const LosOptions& options() const { return options_; }

 private:
  RobotParams robot_;
  LosOptions options_;
  double delta_;
  bool started_ = false;
  double t_prev_ = 0., psi_ = 0.;  // gait phase ψ
  double p_y_ = 0., e_s_ = 0., theta_ref_ = 0., theta_bar_ = 0., phi0_ = 0., omega_eff_ = 0.;
  ControlOutput out_;
};

}  // namespace snakesim
