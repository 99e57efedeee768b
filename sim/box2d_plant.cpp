#include "sim/box2d_plant.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "sim/snake_dynamics.h"
#include "sim/snake_model.h"

namespace snakesim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Box2D's origin follows the head once it is this far away [m]: float rounding of body positions, and with it
// the joint separation, grows with distance from the origin (about 2e-5 m at 100 m, 1e-6 m within 1 m).
constexpr float kShiftDistance = 1.f;

b2Vec2 ToB2(const Eigen::Vector2d& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
Eigen::Vector2d ToEigen(const b2Vec2& v) { return Eigen::Vector2d(v.x, v.y); }

}  // namespace

Box2dSolver Box2dSolverRule(const Box2dOptions& o, int n, double dt) {
  Box2dSolver s;
  const int per_ms = std::max(1, static_cast<int>(std::ceil(dt / 1e-3 - 1e-9)));
  const int long_body = std::max((2 * n + 24) / 25, (n * n + 1249) / 1250);  // ⌈2n/25⌉, ⌈n²/1250⌉
  s.substeps = o.substeps > 0 ? o.substeps : (n <= 25 ? 1 : long_body) * per_ms;
  s.velocity_iterations = o.velocity_iterations > 0 ? o.velocity_iterations : 20;
  s.position_iterations = o.position_iterations > 0 ? o.position_iterations : 4;
  return s;
}

Box2dPlant::Box2dPlant(const RobotParams& robot, const FrictionParams& friction, const PlantOptions& options)
    : robot_(robot),
      friction_(friction),
      options_(options),
      applied_(Eigen::VectorXd::Zero(robot.n - 1)),
      contact_(Eigen::VectorXd::Zero(robot.n)),
      impulse_(Eigen::Matrix2Xd::Zero(2, robot.n)) {
  conditions_.clear(robot.n - 1);
  build(State(robot.n));
}

PlantFeatures Box2dPlant::features() const {
  PlantFeatures f;
  f.contacts = f.obstacles = f.external_forces = f.joint_stops = f.locks = f.servo = true;
  return f;
}

void Box2dPlant::make_joint(int i) {
  if (joints_[i]) world_->DestroyJoint(joints_[i]);
  if (welds_[i]) world_->DestroyJoint(welds_[i]);
  joints_[i] = nullptr;
  welds_[i] = nullptr;
  const float l = static_cast<float>(robot_.l);
  if (conditions_.is_locked(i)) {
    // A rigid weld (stiffness 0) at the joint's anchors, holding θ_B − θ_A at the lock angle.
    b2WeldJointDef wd;
    wd.bodyA = links_[i];
    wd.bodyB = links_[i + 1];
    wd.localAnchorA = b2Vec2(-l, 0.f);
    wd.localAnchorB = b2Vec2(l, 0.f);
    wd.referenceAngle = static_cast<float>(conditions_.lock_angle(i));
    wd.stiffness = 0.f;
    wd.damping = 0.f;
    wd.collideConnected = false;
    welds_[i] = static_cast<b2WeldJoint*>(world_->CreateJoint(&wd));
    return;
  }
  const Box2dOptions& o = options_.box2d;
  b2RevoluteJointDef jd;
  jd.bodyA = links_[i];
  jd.bodyB = links_[i + 1];
  jd.localAnchorA = b2Vec2(-l, 0.f);
  jd.localAnchorB = b2Vec2(l, 0.f);
  jd.referenceAngle = 0.f;  // φ_i = 0 is straight, whatever the initial shape
  jd.collideConnected = false;
  jd.enableLimit = o.joint_limits;
  jd.lowerAngle = static_cast<float>(-o.joint_limit);
  jd.upperAngle = static_cast<float>(o.joint_limit);
  jd.enableMotor = options_.actuation == Actuation::kServo;
  jd.motorSpeed = 0.f;
  jd.maxMotorTorque = 0.f;
  joints_[i] = static_cast<b2RevoluteJoint*>(world_->CreateJoint(&jd));
}

void Box2dPlant::set_joint_conditions(const JointConditions& c) {
  const JointConditions before = conditions_;
  conditions_ = c;
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i) {
    const bool was = before.is_locked(i), now = c.is_locked(i);
    if (was != now || (now && before.lock_angle(i) != c.lock_angle(i))) make_joint(i);
  }
}

Box2dPlant::~Box2dPlant() = default;  // b2World's destructor frees its bodies and joints

void Box2dPlant::reset(const State& s) {
  assert(s.links() == robot_.n);
  build(s);
  applied_.setZero();
  contact_.setZero();
  perturbation_.reset();
  perturbation_work_ = 0.;
}

std::string Box2dPlant::set_perturbation(const std::optional<Perturbation>& p) {
  if (p) {
    if (p->link < 0 || p->link >= robot_.n)
      return "drag: link " + std::to_string(p->link + 1) + " (1 … " + std::to_string(robot_.n) + ")";
    if (!p->local.allFinite() || !p->target.allFinite() || !std::isfinite(p->stiffness) ||
        !std::isfinite(p->damping) || !(p->stiffness >= 0.) || !(p->damping >= 0.) || !(p->max_force >= 0.))
      return "drag: the point, target, stiffness, damping and max force must be finite and ≥ 0";
  }
  perturbation_ = p;
  return "";
}

double Box2dPlant::apply_perturbation() {
  perturbation_force_.setZero();
  if (!perturbation_) return 0.;
  const Perturbation& p = *perturbation_;
  b2Body* body = links_[p.link];
  const b2Vec2 local = ToB2(p.local);
  const Eigen::Vector2d x = origin_ + ToEigen(body->GetWorldPoint(local));
  const Eigen::Vector2d v = ToEigen(body->GetLinearVelocityFromLocalPoint(local));
  Eigen::Vector2d F = p.stiffness * (p.target - x) - p.damping * v;
  const double norm = F.norm();
  if (norm > p.max_force) F *= p.max_force / norm;
  perturbation_force_ = F;
  body->ApplyForce(ToB2(F), body->GetWorldPoint(local), true);
  return F.dot(v);
}

double Box2dPlant::perturbation_power() const {
  if (!perturbation_) return 0.;
  const b2Body* body = links_[perturbation_->link];
  return perturbation_force_.dot(ToEigen(body->GetLinearVelocityFromLocalPoint(ToB2(perturbation_->local))));
}

void Box2dPlant::build(const State& s) {
  // New float frame: origin at the head, zero angle at the multiple of 2π nearest θ_1.
  build_frame(s.q.head<2>(), kTwoPi * std::round(s.q(2) / kTwoPi), &s);
}

void Box2dPlant::build_frame(const Eigen::Vector2d& origin, double angle0, const State* at) {
  const int n = robot_.n;
  const double d = robot_.com_offset;
  origin_ = origin;
  angle0_ = angle0;
  const State straight(n);
  const State& s = at ? *at : straight;

  world_ = std::make_unique<b2World>(b2Vec2(0.f, 0.f));
  world_->SetAllowSleeping(false);
  links_.clear();

  const SnakeModel model(robot_, friction_);
  const Box2dOptions& o = options_.box2d;
  const bool shapes = o.self_collision || !options_.world.obstacles.empty();
  int index = 0;
  for (const LinkPose& k : model.links(s)) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = ToB2(k.p - origin_);
    bd.angle = static_cast<float>(k.theta - angle0_);
    bd.allowSleep = false;
    b2Body* body = world_->CreateBody(&bd);
    if (shapes) add_link_shape(body, index);
    ++index;
    b2MassData md;
    md.mass = static_cast<float>(robot_.m);
    md.center = b2Vec2(static_cast<float>(d), 0.f);
    md.I = static_cast<float>(robot_.J + robot_.m * d * d);  // Box2D wants I about the body origin
    body->SetMassData(&md);
    // Box2D's linear velocity is the centre of mass's: v_com = v_c + ω × r, r = d e(θ).
    const Eigen::Vector2d e(std::cos(k.theta), std::sin(k.theta)), en(-e.y(), e.x());
    body->SetLinearVelocity(ToB2(k.v + k.omega * d * en));
    body->SetAngularVelocity(static_cast<float>(k.omega));
    links_.push_back(body);
  }

  joints_.assign(n - 1, nullptr);
  welds_.assign(n - 1, nullptr);
  for (int i = 0; i + 1 < n; ++i) make_joint(i);  // revolute, or a weld where locked
  build_world_shapes();
}

void Box2dPlant::add_link_shape(b2Body* body, int index) {
  const Box2dOptions& o = options_.box2d;
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(robot_.l), static_cast<float>(0.5 * o.link_width));
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = 0.f;  // the mass data is set by hand (a fixture of density 0 leaves it alone)
  fd.friction = static_cast<float>(options_.world.contact_friction);
  // Links collide with obstacles always, with each other only with self_collision: a link's group is
  // negative (never collide within the group) without it.
  fd.filter.groupIndex = o.self_collision ? 0 : -1;
  fd.userData.pointer = static_cast<uintptr_t>(index + 1);  // 1-based link index, 0 = obstacle
  body->CreateFixture(&fd);
}

std::string Box2dPlant::set_obstacles(const std::vector<Obstacle>& obstacles) {
  WorldSpec w = options_.world;
  w.obstacles = obstacles;
  if (std::string err = ValidateWorld(w); !err.empty()) return err;
  for (b2Body* b : obstacles_) world_->DestroyBody(b);  // and their contacts
  obstacles_.clear();
  options_.world.obstacles = obstacles;
  if (!obstacles.empty())
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (!links_[i]->GetFixtureList()) add_link_shape(links_[i], static_cast<int>(i));
  build_world_shapes();
  return "";
}

std::string Box2dPlant::set_joint_limits(bool on, double limit) {
  if (!(limit > 0. && limit <= M_PI)) return "plant.box2d.joint_limit must be in (0, π] rad";
  options_.box2d.joint_limits = on;
  options_.box2d.joint_limit = limit;
  for (b2RevoluteJoint* j : joints_)
    if (j) {
      j->SetLimits(static_cast<float>(-limit), static_cast<float>(limit));
      j->EnableLimit(on);
    }
  return "";
}

void Box2dPlant::build_world_shapes() {
  obstacles_.clear();
  for (const Obstacle& ob : options_.world.obstacles) {
    b2BodyDef bd;
    bd.type = b2_staticBody;
    bd.position = ToB2(Eigen::Vector2d(ob.x, ob.y) - origin_);
    bd.angle = ob.type == Obstacle::Type::kBox ? static_cast<float>(ob.angle) : 0.f;
    b2Body* body = world_->CreateBody(&bd);
    b2FixtureDef fd;
    fd.friction = static_cast<float>(options_.world.contact_friction);
    b2CircleShape circle;
    b2PolygonShape box;
    if (ob.type == Obstacle::Type::kCircle) {
      circle.m_radius = static_cast<float>(ob.r);
      fd.shape = &circle;
    } else {
      box.SetAsBox(static_cast<float>(0.5 * ob.w), static_cast<float>(0.5 * ob.h));
      fd.shape = &box;
    }
    body->CreateFixture(&fd);
    obstacles_.push_back(body);
  }
}

void Box2dPlant::accumulate_contact_impulses() {
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const b2Manifold* m = c->GetManifold();
    if (m->pointCount == 0) continue;
    b2WorldManifold wm;
    c->GetWorldManifold(&wm);
    // The impulse on fixture B is +Σ (P_n n + P_t t), on A its opposite (n points from A to B).
    const Eigen::Vector2d n(wm.normal.x, wm.normal.y), t(n.y(), -n.x());  // b2Cross(n, 1)
    Eigen::Vector2d P = Eigen::Vector2d::Zero();
    for (int k = 0; k < m->pointCount; ++k)
      P += static_cast<double>(m->points[k].normalImpulse) * n +
           static_cast<double>(m->points[k].tangentImpulse) * t;
    const uintptr_t a = c->GetFixtureA()->GetUserData().pointer, b = c->GetFixtureB()->GetUserData().pointer;
    if (a > 0) impulse_.col(static_cast<Eigen::Index>(a - 1)) -= P;
    if (b > 0) impulse_.col(static_cast<Eigen::Index>(b - 1)) += P;
  }
}

void Box2dPlant::apply_friction() {
  const FrictionParams& f = friction_;
  const double mg = robot_.m * f.g;
  for (b2Body* body : links_) {
    // The model's law (LinkForce, sim/snake_dynamics.h), everything at the geometric centre (the body
    // origin) as in LinkFriction.
    const b2Transform& xf = body->GetTransform();  // p = geometric centre, q = (cos θ, sin θ)
    const Eigen::Vector2d v = ToEigen(body->GetLinearVelocityFromLocalPoint(b2Vec2(0.f, 0.f)));
    Eigen::Vector2d F;
    LinkForce<double>(f, mg, xf.q.c, xf.q.s, v.x(), v.y(), F.x(), F.y());
    body->ApplyForce(ToB2(F), xf.p, true);
    body->ApplyTorque(static_cast<float>(-f.c_theta * body->GetAngularVelocity()), true);
  }
}

void Box2dPlant::step(const ActuatorCommand& cmd, double dt) {
  const int nj = robot_.n - 1;
  if (dt != solver_dt_) {
    solver_ = Box2dSolverRule(options_.box2d, robot_.n, dt);
    solver_dt_ = dt;
  }
  const bool torque = options_.actuation == Actuation::kTorque;
  if (torque) {
    assert(cmd.tau.size() == nj);
    applied_ = cmd.tau;
    for (int i = 0; i < nj; ++i) applied_(i) = conditions_.applied(i, applied_(i));
  } else {
    assert(cmd.servo_speed.size() == nj && cmd.servo_max_torque.size() == nj);
    for (int i = 0; i < nj; ++i) {
      // The motor drives ω_B − ω_A = φ̇_i towards the command, with the joint's condition on its torque cap.
      if (!joints_[i]) continue;  // locked: welded
      joints_[i]->SetMotorSpeed(static_cast<float>(cmd.servo_speed(i)));
      joints_[i]->SetMaxMotorTorque(
          static_cast<float>(std::abs(conditions_.applied(i, cmd.servo_max_torque(i)))));
    }
    applied_.setZero();
  }
  impulse_.setZero();
  perturbation_work_ = 0.;
  const double h = dt / solver_.substeps;
  for (int k = 0; k < solver_.substeps; ++k) {
    // Forces are cleared after every world step: friction (from the velocities now) and torques each time.
    apply_friction();
    const double power_before = apply_perturbation();
    if (torque)
      for (int i = 0; i < nj; ++i) {
        const float tau = static_cast<float>(applied_(i));
        links_[i]->ApplyTorque(-tau, true);
        links_[i + 1]->ApplyTorque(tau, true);
      }
    world_->Step(static_cast<float>(h), solver_.velocity_iterations, solver_.position_iterations);
    accumulate_contact_impulses();
    if (perturbation_) perturbation_work_ += 0.5 * h * (power_before + perturbation_power());
    if (!torque) {
      const float inv_h = static_cast<float>(1. / h);
      for (int i = 0; i < nj; ++i)
        if (joints_[i]) applied_(i) += joints_[i]->GetMotorTorque(inv_h) / solver_.substeps;
    }
  }
  contact_ = impulse_.colwise().norm().transpose() / dt;
  const b2Vec2 head = links_[0]->GetPosition();
  if (head.LengthSquared() > kShiftDistance * kShiftDistance) {
    world_->ShiftOrigin(head);
    origin_ += ToEigen(head);
  }
}

struct Box2dPlantSnapshot : PlantSnapshot {
  explicit Box2dPlantSnapshot(const Box2dPlant& p)
      : robot(p.robot_),
        friction(p.friction_),
        options(p.options_),
        applied(p.applied_),
        contact(p.contact_),
        solver(p.solver_),
        solver_dt(p.solver_dt_),
        origin(p.origin_),
        angle0(p.angle0_),
        perturbation(p.perturbation_),
        perturbation_force(p.perturbation_force_),
        perturbation_work(p.perturbation_work_),
        conditions(p.conditions_),
        world(CaptureWorld(*p.world_, p.bodies(), p.joints_)) {}

  std::unique_ptr<Plant> restore() const override {
    auto p = std::make_unique<Box2dPlant>(robot, friction, options);
    p->conditions_ = conditions;  // no joint locked (snapshot()): every joint revolute, as built
    // The same bodies, fixtures and joints in the same order: build() with the snapshot's float frame,
    // link shapes where the captured world had them (an obstacle removed live leaves them), then every bit
    // of the world's state over them.
    p->build_frame(origin, angle0);
    for (std::size_t i = 0; i < p->links_.size(); ++i)
      if (world.bodies[i].has_fixture && !p->links_[i]->GetFixtureList())
        p->add_link_shape(p->links_[i], static_cast<int>(i));
    RestoreWorld(*p->world_, p->bodies(), p->joints_, world);
    p->applied_ = applied;
    p->contact_ = contact;
    p->solver_ = solver;
    p->solver_dt_ = solver_dt;
    p->perturbation_ = perturbation;
    p->perturbation_force_ = perturbation_force;
    p->perturbation_work_ = perturbation_work;
    return p;
  }

  RobotParams robot;
  FrictionParams friction;
  PlantOptions options;
  Eigen::VectorXd applied, contact;
  Box2dSolver solver;
  double solver_dt;
  Eigen::Vector2d origin;
  double angle0;
  std::optional<Perturbation> perturbation;
  Eigen::Vector2d perturbation_force;
  double perturbation_work;
  JointConditions conditions;
  Box2dWorldState world;
};

std::unique_ptr<PlantSnapshot> Box2dPlant::snapshot() const {
  // A locked joint is a weld created when it locked: its place in the world's joint lists (which orders the
  // solver) and its impulses are not captured, so a world with one resumes by resimulation instead.
  for (const b2WeldJoint* w : welds_)
    if (w) return nullptr;
  return std::make_unique<Box2dPlantSnapshot>(*this);
}

std::vector<b2Body*> Box2dPlant::bodies() const {
  std::vector<b2Body*> all = links_;
  all.insert(all.end(), obstacles_.begin(), obstacles_.end());
  return all;
}

void Box2dPlant::state_into(State& s) const {
  const int n = robot_.n;
  const b2Vec2 head_local(static_cast<float>(robot_.l), 0.f);
  s.q.resize(n + 2);  // every entry is written below
  s.qd.resize(n + 2);
  const b2Body* head = links_[0];
  s.q.head<2>() = origin_ + ToEigen(head->GetWorldPoint(head_local));
  s.qd.head<2>() = ToEigen(head->GetLinearVelocityFromLocalPoint(head_local));
  s.q(2) = angle0_ + head->GetAngle();
  s.qd(2) = head->GetAngularVelocity();
  for (int i = 0; i + 1 < n; ++i) {
    // Differences of unwrapped body angles: φ_i keeps winding past ±π, as in the model.
    s.q(3 + i) = static_cast<double>(links_[i + 1]->GetAngle()) - links_[i]->GetAngle();
    s.qd(3 + i) = static_cast<double>(links_[i + 1]->GetAngularVelocity()) - links_[i]->GetAngularVelocity();
  }
}

}  // namespace snakesim
