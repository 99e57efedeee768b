#include "io/scenario_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "io/assets.h"
#include "io/scenario_diagnosis.h"
#include "sim/metrics.h"

namespace snakesim {
namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A key whose value names an enum's value, spelt as its table says (sim/enum_table.h).
template <typename E>
E Choice(JsonReader& r, const std::string& key, E def, const EnumTable<E>& table) {
  return *ValueOf(table, r.choice(key, NameOf(table, def), NamesOf(table)));
}

void ReadFriction(JsonReader& r, FrictionParams& f) {
  const std::string preset = r.choice("preset", "", {"table1", "table2"});
  if (preset == "table1") f = FrictionParams{};
  if (preset == "table2") f = FrictionParams::TableII();
  f.c_t = r.number("c_t", f.c_t, 0., kInf);
  f.c_n = r.number("c_n", f.c_n, 0., kInf);
  f.c_theta = r.number("c_theta", f.c_theta, 0., kInf);
  f.mu_t = r.number("mu_t", f.mu_t, 0., kInf);
  f.mu_n = r.number("mu_n", f.mu_n, 0., kInf);
  f.g = r.number("g", f.g, 0., kInf);
  f.v_reg = r.number("v_reg", f.v_reg, 0., kInf, true);
  r.finish();
}

void ReadRobot(JsonReader& r, RobotParams& p) {
  const std::string variant = r.choice("inertia_variant", "rod", {"rod", "table1_literal"});
  if (variant == "table1_literal") p.J = RobotParams::TableILiteral().J;
  p.n = r.integer("n", p.n, 2, 1000);
  // Upper bounds keep Box2D's float bodies valid (it asserts on a non-finite position; sim/scenario.cpp).
  p.l = 0.5 * r.number("link_length", 2. * p.l, 0., kMaxLinkLength, true);
  p.m = r.number("mass", p.m, 0., kMaxLinkMass, true);
  p.J = r.number("inertia", p.J, 0., kMaxLinkMass * kMaxLinkLength * kMaxLinkLength, true);
  p.com_offset = r.number("com_offset", p.com_offset, -kInf, kInf);
  if (std::abs(p.com_offset) >= p.l)
    r.fail("com_offset", "must lie within the link: |com_offset| < link_length / 2");
  if (p.J < kMinInertiaRatio * p.m * p.l * p.l) {
    std::ostringstream what;
    if (!r.has("inertia")) what << "(the default, " << p.J << ") ";
    what << "must be >= " << kMinInertiaRatio
         << " m (link_length / 2)^2 = " << kMinInertiaRatio * p.m * p.l * p.l
         << " (a uniform rod has m (link_length / 2)^2 / 3)";
    r.fail("inertia", what.str());
  }
  r.finish();
}

void ReadPlant(JsonReader& r, Scenario& s) {
  s.plant.type = Choice(r, "type", PlantType::kBox2d, PlantTypes());
  s.plant.actuation = Choice(r, "actuation", Actuation::kTorque, Actuations());
  s.plant.dt = r.number("dt", s.plant.dt, 1e-6, 0.1);
  if (auto f = r.object("friction")) ReadFriction(*f, s.plant_friction);
  if (auto b = r.object("box2d")) {
    Box2dOptions& o = s.plant.box2d;
    // 0: the rule of Box2dSolverRule (sim/box2d_plant.h).
    o.velocity_iterations = b->integer("velocity_iterations", o.velocity_iterations, 0, 1000);
    o.position_iterations = b->integer("position_iterations", o.position_iterations, 0, 1000);
    o.substeps = b->integer("substeps", o.substeps, 0, 1000);
    o.joint_limits = b->boolean("joint_limits", o.joint_limits);
    o.joint_limit = b->number("joint_limit", o.joint_limit, 0., M_PI, true);
    o.self_collision = b->boolean("self_collision", o.self_collision);
    o.link_width = b->number("link_width", o.link_width, 0., kMaxLinkLength, true);
    b->finish();
  }
  if (s.plant.actuation == Actuation::kServo && s.plant.type != PlantType::kBox2d)
    r.fail("actuation", "servo actuation needs plant.type = box2d");
  r.finish();
}

// The serpenoid's numbers. With `ranged` false their ranges are left to CheckGains (the gains' serpenoid:
// one validator for files and live edits, sim/controller_gains.h); the gait's are checked here.
void ReadSerpenoid(JsonReader& r, SerpenoidParams& p, bool ranged) {
  const double lo = ranged ? 0. : -kInf;
  p.alpha = r.number("alpha", p.alpha, lo, ranged ? kMaxSerpenoidAlpha : kInf);
  p.v = r.number("v", p.v, lo, ranged ? kMaxSerpenoidRate : kInf);
  p.T = r.number("T", p.T, lo, ranged ? kMaxSerpenoidRate : kInf);
  r.finish();
}

// A fixed-length array of numbers (gains; their range is CheckGains').
Eigen::VectorXd ReadGainVector(JsonReader& r, const std::string& key, const Eigen::VectorXd& def, int size) {
  if (!r.has(key)) {
    r.numbers(key, -kInf, kInf);  // marks it as known
    return def;
  }
  const std::vector<double> v = r.numbers(key, -kInf, kInf);
  if (static_cast<int>(v.size()) != size)
    r.fail(key, "must be an array of " + std::to_string(size) + " numbers >= 0");
  return Eigen::Map<const Eigen::VectorXd>(v.data(), size);
}

void ReadGainsInto(JsonReader& r, ControllerGains& g, int n) {
  g.K_w1 = ReadGainVector(r, "K_w1", g.K_w1, 3);
  g.K_w2 = ReadGainVector(r, "K_w2", g.K_w2, 3);
  g.K_phi = ReadGainVector(r, "K_phi", g.K_phi, n - 1);
  g.torque_limit = r.number("torque_limit", g.torque_limit, -kInf, kInf);
  r.finish();
}

// controller.schedule: [{"failed": [j, …], "gains": {controller.gains keys}}] (sim/gain_schedule.h); an
// entry's gains are the controller's with its keys replaced.
void ReadSchedule(JsonReader& r, Scenario& s) {
  const bool given = r.has("schedule");
  std::vector<JsonReader> entries = r.objects("schedule");
  if (given && s.controller != ControllerKind::kCostDescent &&
      s.controller != ControllerKind::kCostDescentAdaptive)
    r.fail("schedule", "is only read with type 'cost_descent' or 'cost_descent_adaptive'");
  for (JsonReader& e : entries) {
    GainScheduleEntry entry;
    const std::vector<double> f = e.numbers("failed", 1., s.robot.n - 1);
    if (f.empty()) e.fail("failed", "must list the failed joints (1-based), e.g. [5]");
    for (double j : f) {
      if (j != std::round(j)) e.fail("failed", "must be joint numbers (whole numbers 1 … n − 1)");
      entry.failed.push_back(static_cast<int>(j) - 1);
    }
    std::sort(entry.failed.begin(), entry.failed.end());
    if (std::adjacent_find(entry.failed.begin(), entry.failed.end()) != entry.failed.end())
      e.fail("failed", "lists a joint twice");
    for (const GainScheduleEntry& other : s.schedule)
      if (other.failed == entry.failed) e.fail("failed", "is the failed set of an earlier entry");
    if (!e.has("gains"))
      e.fail("gains", "is required: the gains while these joints have failed (controller.gains keys)");
    entry.gains = s.gains;
    if (auto g = e.object("gains")) ReadGainsInto(*g, entry.gains, s.robot.n);
    if (const std::string err = CheckGains(entry.gains, s.robot.n); !err.empty())
      throw InputError(e.file() + ": " + e.key_path("gains") + ": " + err);
    e.finish();
    s.schedule.push_back(std::move(entry));
  }
}

// controller.los: the LOS path follower's own keys (sim/los_path_following.h, LosOptions).
void ReadLos(JsonReader& r, LosOptions& o) {
  o.kp = r.number("kp", o.kp, 0., 1e6);
  o.kd = r.number("kd", o.kd, 0., 1e6);
  o.k_theta = r.number("k_theta", o.k_theta, 0., 1e3);
  o.lookahead = r.number("lookahead", o.lookahead, 0., 1e6, true);
  o.phi0_max = r.number("phi0_max", o.phi0_max, 0., M_PI);
  o.speed_gain = r.number("speed_gain", o.speed_gain, 0., 1e3);
  o.omega_max_ratio = r.number("omega_max_ratio", o.omega_max_ratio, 1., 100.);
  o.point = r.choice("point", "cm", {"cm", "head"}) == "head" ? LosPoint::kHead : LosPoint::kCentreOfMass;
  r.finish();
}

// controller.adaptive: the failure-aware variant's own keys (sim/cost_descent_adaptive_controller.h).
void ReadAdaptive(JsonReader& r, AdaptiveOptions& o) {
  o.failed_phi_weight = r.number("failed_phi_weight", o.failed_phi_weight, 0., 1e3);
  o.neighbour_phi_weight = r.number("neighbour_phi_weight", o.neighbour_phi_weight, 0., 1e3);
  o.amplitude_exponent = r.number("amplitude_exponent", o.amplitude_exponent, 0., 2.);
  o.max_alpha = r.number("max_alpha", o.max_alpha, 0., M_PI, true);
  r.finish();
}

void ReadController(JsonReader& r, Scenario& s, bool& friction_given) {
  s.controller = Choice(r, "type", ControllerKind::kGait, ControllerKinds());
  const std::string type = ToString(s.controller);
  s.control_period = r.number("period", s.control_period, 0., 1.);
  if (auto f = r.object("friction")) {
    ReadFriction(*f, s.controller_friction);
    friction_given = true;
  }
  SerpenoidParams& sp = s.controller == ControllerKind::kGait ? s.gait.serpenoid : s.gains.serpenoid;
  if (auto o = r.object("serpenoid")) ReadSerpenoid(*o, sp, s.controller == ControllerKind::kGait);
  if (s.controller == ControllerKind::kGait && r.has("gains"))
    r.fail("gains", "is only read with type 'cost_descent', 'cost_descent_adaptive' or 'los_path_following'");
  if (s.controller != ControllerKind::kGait && r.has("gait")) r.fail("gait", "is only read with type 'gait'");
  if (s.controller != ControllerKind::kLosPathFollowing && r.has("los"))
    r.fail("los", "is only read with type 'los_path_following' (this one is '" + type + "')");
  if (s.controller != ControllerKind::kCostDescentAdaptive && r.has("adaptive"))
    r.fail("adaptive", "is only read with type 'cost_descent_adaptive' (this one is '" + type + "')");
  if (auto o = r.object("los")) ReadLos(*o, s.los);
  if (auto o = r.object("adaptive")) ReadAdaptive(*o, s.adaptive);
  if (auto g = r.object("gait")) {
    s.gait.kp = g->number("kp", s.gait.kp, 0., 1e6);
    s.gait.kd = g->number("kd", s.gait.kd, 0., 1e6);
    g->finish();
  }
  if (auto g = r.object("gains")) ReadGainsInto(*g, s.gains, s.robot.n);
  if (s.controller != ControllerKind::kGait)
    if (const std::string e = CheckGains(s.gains, s.robot.n); !e.empty())
      throw InputError(r.file() + ": " + e);
  ReadSchedule(r, s);
  r.finish();
}

void ReadInitial(JsonReader& r, Scenario& s) {
  InitialState& i = s.initial;
  i.x_h = r.number("x_h", i.x_h, -1e6, 1e6);
  i.y_h = r.number("y_h", i.y_h, -1e6, 1e6);
  i.theta_1 = r.number("theta_1", i.theta_1, -1e3, 1e3);
  i.shape = Choice(r, "shape", InitialShape::kStraight, InitialShapes());
  const std::vector<double> phi = r.numbers("phi", -1e3, 1e3);
  if (i.shape == InitialShape::kExplicit) {
    if (static_cast<int>(phi.size()) != s.robot.n - 1)
      r.fail("phi", "shape 'explicit' needs n - 1 = " + std::to_string(s.robot.n - 1) + " joint angles");
    i.phi = Eigen::Map<const Eigen::VectorXd>(phi.data(), static_cast<Eigen::Index>(phi.size()));
  } else if (!phi.empty()) {
    r.fail("phi", "is only read with shape 'explicit'");
  }
  r.finish();
}

// Each reference type reads its own keys; any other key is unknown (JsonReader::finish).
void ReadReference(JsonReader& r, Scenario& s) {
  ReferenceSpec& f = s.reference;
  f.kind = Choice(r, "type", ReferenceKind::kStraight, ReferenceKinds());
  const std::string type = ToString(f.kind);
  if (r.has("origin")) {
    const std::vector<double> o = r.numbers("origin", -1e6, 1e6);
    if (o.size() != 2) r.fail("origin", "must be [x, y] in metres");
    f.origin = Eigen::Vector2d(o[0], o[1]);
  } else {
    r.numbers("origin", -1e6, 1e6);
  }
  const bool has_heading = f.kind == ReferenceKind::kStraight || f.kind == ReferenceKind::kCircle ||
                           f.kind == ReferenceKind::kOperator;
  if (has_heading) f.heading = r.number("heading", f.heading, -1e3, 1e3);
  switch (f.kind) {
    case ReferenceKind::kStraight:
      f.speed = r.number("speed", f.speed, -1e3, 1e3);
      break;
    case ReferenceKind::kRightTurn:
      f.speed = r.number("speed", f.speed, 0., 1e3);
      f.turn_time = r.number("turn_time", f.turn_time, 0., kInf);
      break;
    case ReferenceKind::kSine:
      f.vx = r.number("vx", 0.05, 0., 1e3, true);
      break;
    case ReferenceKind::kSineSec6:
      f.vx = r.number("vx", 0.15, 0., 1e3, true);
      f.L = r.number("L", f.L, -1e3, 1e3);
      f.b = r.number("b", f.b, -1e3, 1e3);
      break;
    case ReferenceKind::kCircle:
      f.radius = r.number("radius", f.radius, 0., 1e6, true);
      f.speed = r.number("speed", f.speed, 0., 1e3);
      f.direction = r.choice("direction", "left", {"left", "right"}) == "left" ? 1 : -1;
      break;
    case ReferenceKind::kOperator:
      f.speed = r.number("speed", f.speed, -1e3, 1e3);
      f.turn_rate = r.number("turn_rate", f.turn_rate, -1e3, 1e3);
      break;
  }
  // A key of another reference type: say which types read it, rather than "unknown key".
  static const std::vector<std::pair<std::string, std::string>> kReadBy = {
      {"heading", "straight, circle, operator"},
      {"speed", "straight, right_turn, circle, operator"},
      {"turn_time", "right_turn"},
      {"vx", "sine, sine_sec6"},
      {"L", "sine_sec6"},
      {"b", "sine_sec6"},
      {"radius", "circle"},
      {"direction", "circle"},
      {"turn_rate", "operator"}};
  for (const auto& [key, types] : kReadBy)
    if (r.has(key) && !r.was_read(key))
      r.fail(key, "is only read with reference.type " + types + " (this one is '" + type + "')");
  r.finish();
}

// world: {"obstacles": [{"type": "circle", "x", "y", "r"} | {"type": "box", "x", "y", "w", "h", "angle"}],
// "contact_friction"} (sim/world.h).
void ReadWorld(JsonReader& r, Scenario& s) {
  WorldSpec& w = s.plant.world;
  w.contact_friction = r.number("contact_friction", w.contact_friction, 0., 1e3);
  for (JsonReader& o : r.objects("obstacles")) {
    Obstacle ob;
    if (!o.has("type")) o.fail("type", "is required ('circle' or 'box')");
    ob.type = o.choice("type", "circle", {"circle", "box"}) == "box" ? Obstacle::Type::kBox
                                                                     : Obstacle::Type::kCircle;
    for (const char* k : {"x", "y"})
      if (!o.has(k)) o.fail(k, "is required (the obstacle's centre, m)");
    ob.x = o.number("x", 0., -1e5, 1e5);
    ob.y = o.number("y", 0., -1e5, 1e5);
    if (ob.type == Obstacle::Type::kCircle) {
      if (!o.has("r")) o.fail("r", "is required (the circle's radius, m)");
      ob.r = o.number("r", ob.r, 0., 1e5, true);
    } else {
      for (const char* k : {"w", "h"})
        if (!o.has(k)) o.fail(k, "is required (the box's width and height, m)");
      ob.w = o.number("w", ob.w, 0., 1e5, true);
      ob.h = o.number("h", ob.h, 0., 1e5, true);
      ob.angle = o.number("angle", 0., -1e3, 1e3);
    }
    // When it is there [s] (a session saved with obstacles added or deleted live).
    ob.from = o.number("from", 0., 0., 1e9);
    ob.until = o.number("until", ob.until, 0., std::numeric_limits<double>::infinity());
    if (!(ob.until > ob.from)) o.fail("until", "must be after from (" + std::to_string(ob.from) + " s)");
    o.finish();
    w.obstacles.push_back(ob);
  }
  r.finish();
  if (!w.obstacles.empty() && s.plant.type == PlantType::kModel)
    r.fail("obstacles", "need plant.type = box2d: the model plant has no contacts");
}

// The modes a failure key is read with, for the message refusing it on the others ("'locked'").
std::string ModesOfKey(const char* key) {
  std::string out;
  for (const EnumName<FailureMode>& m : FailureModes())
    if (FailureKeyApplies(m.value, key)) out += std::string(out.empty() ? "'" : " or '") + m.name + "'";
  return out;
}

// The keys of failures[k]'s mode (sim/failures.h); the others are refused naming the key and the mode.
void ReadFailureModeKeys(JsonReader& f, FailureSpec& spec) {
  for (const char* key : FailureModeKeys())
    if (f.has(key) && !FailureKeyApplies(spec.mode, key))
      f.fail(key, "is only read with mode " + ModesOfKey(key) + " (this failure's mode is '" +
                      ToString(spec.mode) + "')");
  switch (spec.mode) {
    case FailureMode::kLocked:
      spec.angle = f.number("angle", spec.angle, -1e3, 1e3);
      if (f.has("angle") && spec.at != 0.) {
        std::ostringstream m;
        m << "needs at = 0 (the run starts locked at that angle; at = " << spec.at
          << " would need the joint to jump there): leave 'angle' out to lock the joint where it is at 'at'";
        f.fail("angle", m.str());
      }
      spec.release = f.boolean("release", spec.release);
      spec.release_after = f.number("release_after", spec.release_after, 0., 1e6, true);
      if (f.has("release_after") && !spec.release) f.fail("release_after", "is only read with release: true");
      break;
    case FailureMode::kWeak:
      spec.torque_scale = f.number("torque_scale", spec.torque_scale, 0., 1.);
      spec.torque_limit = f.number("torque_limit", spec.torque_limit, 0., kInf, true);
      break;
    case FailureMode::kIntermittent:
      spec.on = f.number("on", spec.on, 0., 1e6, true);
      spec.off = f.number("off", spec.off, 0., 1e6, true);
      break;
    case FailureMode::kSensorBias:
      spec.bias = f.number("bias", spec.bias, -M_PI, M_PI);
      break;
    case FailureMode::kFree:
    case FailureMode::kSensorFrozen:
      break;
  }
}

void ReadFailures(JsonReader& top, Scenario& s) {
  for (JsonReader& f : top.objects("failures")) {
    FailureSpec spec;
    if (!f.has("joint")) f.fail("joint", "is required (1 .. n - 1)");
    spec.joint = f.integer("joint", 1, 1, s.robot.n - 1) - 1;
    spec.at = f.number("at", 0., 0., kInf);
    spec.until = f.number("until", kInf, 0., kInf);
    if (!(spec.until > spec.at)) f.fail("until", "must be later than 'at'");
    spec.mode = Choice(f, "mode", FailureMode::kFree, FailureModes());
    ReadFailureModeKeys(f, spec);
    f.finish();
    s.failures.push_back(spec);
  }
}

// estimator: {"type": "truth" | "ekf" | "pseudo_diff", with "ekf" the fields of EkfOptions (sim/ekf.h), with
// "pseudo_diff" cutoff_hz (sim/pseudo_diff_estimator.h)}.
void ReadEstimator(JsonReader& r, Scenario& s) {
  s.estimator = Choice(r, "type", EstimatorKind::kTruth, EstimatorKinds());
  if (s.estimator != EstimatorKind::kPseudoDiff && r.has("cutoff_hz"))
    r.fail("cutoff_hz", "is only read with estimator.type 'pseudo_diff'");
  if (s.estimator == EstimatorKind::kPseudoDiff) {
    s.pseudo_diff.cutoff_hz = r.number("cutoff_hz", s.pseudo_diff.cutoff_hz, 1e-3, 1e6);
  }
  if (s.estimator != EstimatorKind::kEkf) {
    for (const char* key :
         {"sigma_tau", "sigma_meas", "initial_std_pos", "initial_std_angle", "initial_std_vel",
          "initial_std_rate", "process_noise_pos", "process_noise_angle", "process_noise_vel",
          "process_noise_rate", "max_substep", "transition", "jacobian_every", "mean", "jacobian",
          "covariance_update", "wrap_angle_innovation"})
      if (r.has(key)) r.fail(key, "is only read with estimator.type 'ekf'");
    r.finish();
    return;
  }
  EkfOptions& k = s.ekf;
  k.sigma_tau = r.number("sigma_tau", k.sigma_tau, 0., 1e3);
  k.sigma_meas = r.number("sigma_meas", k.sigma_meas, 0., 1e3, true);
  k.initial_std_pos = r.number("initial_std_pos", k.initial_std_pos, 0., 1e3, true);
  k.initial_std_angle = r.number("initial_std_angle", k.initial_std_angle, 0., 1e3, true);
  k.initial_std_vel = r.number("initial_std_vel", k.initial_std_vel, 0., 1e3, true);
  k.initial_std_rate = r.number("initial_std_rate", k.initial_std_rate, 0., 1e3, true);
  k.process_noise_pos = r.number("process_noise_pos", k.process_noise_pos, 0., 1e3);
  k.process_noise_angle = r.number("process_noise_angle", k.process_noise_angle, 0., 1e3);
  k.process_noise_vel = r.number("process_noise_vel", k.process_noise_vel, 0., 1e3);
  k.process_noise_rate = r.number("process_noise_rate", k.process_noise_rate, 0., 1e3);
  k.max_substep = r.number("max_substep", k.max_substep, 1e-6, 1., false);
  k.transition = r.choice("transition", "euler", {"euler", "rk4"}) == "rk4" ? TransitionJacobian::kRk4
                                                                            : TransitionJacobian::kEuler;
  k.jacobian_every = r.integer("jacobian_every", k.jacobian_every, 1, 1000);
  k.mean = r.choice("mean", MeanPropagationName(k.mean), {"taylor2", "rk4"}) == "rk4"
               ? MeanPropagation::kRk4
               : MeanPropagation::kTaylor2;
  k.jacobian = r.choice("jacobian", "analytic", {"analytic", "autodiff"}) == "autodiff"
                   ? JacobianMethod::kAutoDiff
                   : JacobianMethod::kAnalytic;
  k.covariance_update = r.choice("covariance_update", "standard", {"standard", "joseph"}) == "joseph"
                            ? CovarianceUpdate::kJoseph
                            : CovarianceUpdate::kStandard;
  k.wrap_angle_innovation = r.boolean("wrap_angle_innovation", k.wrap_angle_innovation);
  r.finish();
}

void ReadNoise(JsonReader& r, Scenario& s) {
  s.noise.torque_sigma = r.number("torque_sigma", s.noise.torque_sigma, 0., 1e3);
  s.noise.measurement_sigma = r.number("measurement_sigma", s.noise.measurement_sigma, 0., 1e3);
  r.finish();
}

}  // namespace

Scenario ParseScenario(const nlohmann::json& j, const std::string& file) {
  Scenario s;
  s.source = file;
  JsonReader r(j, "", file);
  s.name = r.text("name", fs::path(file).stem().string());
  s.description = r.text("description", "");
  s.duration = r.number("duration", s.duration, 0., 1e7);
  s.seed =
      static_cast<unsigned>(r.integer("seed", static_cast<int>(s.seed), 0, std::numeric_limits<int>::max()));
  // Order matters: n first (phi, failures and K_phi sizes depend on it), then what refers to it.
  if (auto o = r.object("robot")) ReadRobot(*o, s.robot);
  if (auto o = r.object("plant")) ReadPlant(*o, s);
  bool controller_friction_given = false;
  if (auto o = r.object("controller")) ReadController(*o, s, controller_friction_given);
  // Unless told otherwise the controller's model knows the plant's friction (paper Cases 1-2).
  if (!controller_friction_given) s.controller_friction = s.plant_friction;
  if (auto o = r.object("initial")) ReadInitial(*o, s);
  if (auto o = r.object("reference")) ReadReference(*o, s);
  if (auto o = r.object("world")) ReadWorld(*o, s);
  ReadFailures(r, s);
  if (auto o = r.object("estimator")) ReadEstimator(*o, s);
  if (auto o = r.object("noise")) ReadNoise(*o, s);
  if (auto o = r.object("diagnosis")) ReadDiagnosis(*o, s);
  if (auto p = r.object("paper")) {
    // Only names of metrics (sim/metrics.h): reading each one marks it known, finish() rejects the rest.
    for (const std::string& key : MetricNames()) {
      const double v = p->number(key, 0., -kInf, kInf);
      if (p->has(key)) s.paper.emplace_back(key, v);
    }
    p->finish();
  }
  r.finish();
  // ValidateScenario checks controller.period too (ValidateControlPeriod, sim/scenario.h).
  const std::string err = ValidateScenario(s);
  if (!err.empty()) throw InputError(file + ": " + err);
  return s;
}

namespace {
// nlohmann's parse errors quote the whole token read so far ("last read: '…'"), which can be most of the
// file: keep its end, where the error is.
std::string ShortJsonError(std::string what) {
  const std::string tag = "last read: '";
  const size_t p = what.find(tag);
  if (p == std::string::npos || what.size() - p - tag.size() <= 60) return what;
  size_t tail = what.size() - 50;
  while (tail < what.size() && (static_cast<unsigned char>(what[tail]) & 0xC0) == 0x80) ++tail;  // UTF-8
  return what.substr(0, p + tag.size()) + "..." + what.substr(tail);
}
}  // namespace

nlohmann::json ParseScenarioJsonText(const std::string& text, const std::string& file) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError(file + ": not valid JSON: " + ShortJsonError(e.what()));
  }
  CheckDuplicateKeys(text, file);
  return doc;
}

nlohmann::json LoadScenarioJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open scenario file");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read scenario file");
  return ParseScenarioJsonText(text.str(), path);
}

Scenario LoadScenario(const std::string& path) { return ParseScenario(LoadScenarioJson(path), path); }

}  // namespace snakesim
