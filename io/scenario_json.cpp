#include "io/scenario_json.h"

#include <cmath>

#include "io/scenario_diagnosis.h"

namespace snakesim {

namespace {

using nlohmann::json;

json FrictionJson(const FrictionParams& f) {
  return json{{"c_t", f.c_t},   {"c_n", f.c_n}, {"c_theta", f.c_theta}, {"mu_t", f.mu_t},
              {"mu_n", f.mu_n}, {"g", f.g},     {"v_reg", f.v_reg}};
}

json SerpenoidJson(const SerpenoidParams& p) { return json{{"alpha", p.alpha}, {"v", p.v}, {"T", p.T}}; }

json VectorJson(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

void SetFinite(json& j, const char* key, double v) {
  if (std::isfinite(v)) j[key] = v;
}

json ReferenceJson(const ReferenceSpec& f) {
  json r{{"type", ToString(f.kind)}};
  if (std::isfinite(f.origin.x()) && std::isfinite(f.origin.y())) r["origin"] = {f.origin.x(), f.origin.y()};
  switch (f.kind) {
    case ReferenceKind::kStraight:
      SetFinite(r, "heading", f.heading), r["speed"] = f.speed;
      break;
    case ReferenceKind::kRightTurn:
      r["speed"] = f.speed, r["turn_time"] = f.turn_time;
      break;
    case ReferenceKind::kSine:
      r["vx"] = f.vx;
      break;
    case ReferenceKind::kSineSec6:
      r["vx"] = f.vx;
      SetFinite(r, "L", f.L), SetFinite(r, "b", f.b);
      break;
    case ReferenceKind::kCircle:
      SetFinite(r, "heading", f.heading);
      r["radius"] = f.radius, r["speed"] = f.speed, r["direction"] = f.direction > 0 ? "left" : "right";
      break;
    case ReferenceKind::kOperator:
      SetFinite(r, "heading", f.heading);
      r["speed"] = f.speed, r["turn_rate"] = f.turn_rate;
      break;
  }
  return r;
}

json EstimatorJson(const Scenario& s) {
  json e{{"type", ToString(s.estimator)}};
  if (s.estimator == EstimatorKind::kPseudoDiff) e["cutoff_hz"] = s.pseudo_diff.cutoff_hz;
  if (s.estimator != EstimatorKind::kEkf) return e;
  const EkfOptions& k = s.ekf;
  e["sigma_tau"] = k.sigma_tau, e["sigma_meas"] = k.sigma_meas;
  e["initial_std_pos"] = k.initial_std_pos, e["initial_std_angle"] = k.initial_std_angle;
  e["initial_std_vel"] = k.initial_std_vel, e["initial_std_rate"] = k.initial_std_rate;
  e["process_noise_pos"] = k.process_noise_pos, e["process_noise_angle"] = k.process_noise_angle;
  e["process_noise_vel"] = k.process_noise_vel, e["process_noise_rate"] = k.process_noise_rate;
  e["max_substep"] = k.max_substep;
  e["transition"] = k.transition == TransitionJacobian::kRk4 ? "rk4" : "euler";
  e["jacobian_every"] = k.jacobian_every;
  e["mean"] = MeanPropagationName(k.mean);
  e["jacobian"] = k.jacobian == JacobianMethod::kAutoDiff ? "autodiff" : "analytic";
  e["covariance_update"] = k.covariance_update == CovarianceUpdate::kJoseph ? "joseph" : "standard";
  e["wrap_angle_innovation"] = k.wrap_angle_innovation;
  return e;
}

json FailureJson(const FailureSpec& f) {
  json e{{"joint", f.joint + 1}, {"at", f.at}};
  SetFinite(e, "until", f.until);
  e["mode"] = ToString(f.mode);
  switch (f.mode) {
    case FailureMode::kLocked:
      SetFinite(e, "angle", f.angle);
      e["release"] = f.release;
      if (f.release) e["release_after"] = f.release_after;
      break;
    case FailureMode::kWeak:
      e["torque_scale"] = f.torque_scale;
      SetFinite(e, "torque_limit", f.torque_limit);
      break;
    case FailureMode::kIntermittent:
      e["on"] = f.on, e["off"] = f.off;
      break;
    case FailureMode::kSensorBias:
      e["bias"] = f.bias;
      break;
    case FailureMode::kFree:
    case FailureMode::kSensorFrozen:
      break;
  }
  return e;
}

// controller.gains (empty vectors mean the defaults, sized from n when the controller is built: left out).
json GainsJson(const ControllerGains& gains, int n) {
  json g = json::object();
  if (gains.K_w1.size() == 3) g["K_w1"] = VectorJson(gains.K_w1);
  if (gains.K_w2.size() == 3) g["K_w2"] = VectorJson(gains.K_w2);
  if (gains.K_phi.size() == n - 1) g["K_phi"] = VectorJson(gains.K_phi);
  SetFinite(g, "torque_limit", gains.torque_limit);
  return g;
}

// The controller section: its type's own keys, the gains and a schedule.
json ControllerJson(const Scenario& s) {
  json c{{"type", ToString(s.controller)},
         {"period", s.control_period},
         {"friction", FrictionJson(s.controller_friction)},
         {"serpenoid", SerpenoidJson(s.serpenoid())}};
  if (s.controller == ControllerKind::kGait) {
    c["gait"] = {{"kp", s.gait.kp}, {"kd", s.gait.kd}};
  } else {
    c["gains"] = GainsJson(s.gains, s.robot.n);
    if (!s.schedule.empty()) {
      json sched = json::array();
      for (const GainScheduleEntry& e : s.schedule) {
        json failed = json::array();
        for (int j : e.failed) failed.push_back(j + 1);
        sched.push_back({{"failed", failed}, {"gains", GainsJson(e.gains, s.robot.n)}});
      }
      c["schedule"] = sched;
    }
  }
  if (s.controller == ControllerKind::kLosPathFollowing) {
    const LosOptions& o = s.los;
    c["los"] = {{"kp", o.kp},
                {"kd", o.kd},
                {"k_theta", o.k_theta},
                {"lookahead", o.lookahead},
                {"phi0_max", o.phi0_max},
                {"speed_gain", o.speed_gain},
                {"omega_max_ratio", o.omega_max_ratio},
                {"point", o.point == LosPoint::kHead ? "head" : "cm"}};
  }
  if (s.controller == ControllerKind::kCostDescentAdaptive) {
    const AdaptiveOptions& o = s.adaptive;
    c["adaptive"] = {{"failed_phi_weight", o.failed_phi_weight},
                     {"neighbour_phi_weight", o.neighbour_phi_weight},
                     {"amplitude_exponent", o.amplitude_exponent},
                     {"max_alpha", o.max_alpha}};
  }
  return c;
}

}  // namespace

json ScenarioToJson(const Scenario& s) {
  json j;
  j["name"] = s.name;
  if (!s.description.empty()) j["description"] = s.description;
  j["duration"] = s.duration;
  j["seed"] = s.seed;
  j["robot"] = {{"n", s.robot.n},
                {"link_length", 2. * s.robot.l},
                {"mass", s.robot.m},
                {"inertia", s.robot.J},
                {"com_offset", s.robot.com_offset}};
  json plant{{"type", ToString(s.plant.type)},
             {"actuation", ToString(s.plant.actuation)},
             {"dt", s.plant.dt},
             {"friction", FrictionJson(s.plant_friction)}};
  plant["box2d"] = {{"velocity_iterations", s.plant.box2d.velocity_iterations},
                    {"position_iterations", s.plant.box2d.position_iterations},
                    {"substeps", s.plant.box2d.substeps},
                    {"joint_limits", s.plant.box2d.joint_limits},
                    {"joint_limit", s.plant.box2d.joint_limit},
                    {"self_collision", s.plant.box2d.self_collision},
                    {"link_width", s.plant.box2d.link_width}};
  j["plant"] = plant;
  json obstacles = json::array();
  for (const Obstacle& o : s.plant.world.obstacles) {
    if (o.type == Obstacle::Type::kCircle)
      obstacles.push_back({{"type", "circle"}, {"x", o.x}, {"y", o.y}, {"r", o.r}});
    else
      obstacles.push_back(
          {{"type", "box"}, {"x", o.x}, {"y", o.y}, {"w", o.w}, {"h", o.h}, {"angle", o.angle}});
    if (o.from > 0.) obstacles.back()["from"] = o.from;
    if (std::isfinite(o.until)) obstacles.back()["until"] = o.until;
  }
  j["world"] = {{"contact_friction", s.plant.world.contact_friction}, {"obstacles", obstacles}};
  j["controller"] = ControllerJson(s);
  json init{{"x_h", s.initial.x_h},
            {"y_h", s.initial.y_h},
            {"theta_1", s.initial.theta_1},
            {"shape", ToString(s.initial.shape)}};
  if (s.initial.shape == InitialShape::kExplicit) init["phi"] = VectorJson(s.initial.phi);
  j["initial"] = init;
  j["reference"] = ReferenceJson(s.reference);
  json failures = json::array();
  for (const FailureSpec& f : s.failures) failures.push_back(FailureJson(f));
  if (!failures.empty()) j["failures"] = failures;
  j["estimator"] = EstimatorJson(s);
  j["noise"] = {{"torque_sigma", s.noise.torque_sigma}, {"measurement_sigma", s.noise.measurement_sigma}};
  // (Only when it is not the default oracle, so that every document before the block stays as it was.)
  if (DiagnosisJson(s.diagnosis) != DiagnosisJson(DiagnosisOptions{}))
    j["diagnosis"] = DiagnosisJson(s.diagnosis);
  if (!s.paper.empty()) {
    json p = json::object();
    for (const auto& [k, v] : s.paper) p[k] = v;
    j["paper"] = p;
  }
  return j;
}

}  // namespace snakesim
