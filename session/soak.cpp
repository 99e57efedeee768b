#include "session/soak.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>

#include "session/front_end.h"
#include "session/loop.h"
#include "session/registry.h"
#include "session/requests.h"
#include "session/session.h"

namespace snakesim {

Memory ReadMemory() {
  Memory m;
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {  // "VmHWM:\t   12345 kB"
    if (line.rfind("VmHWM:", 0) == 0) m.hwm_kb = std::atol(line.c_str() + 6);
    if (line.rfind("VmRSS:", 0) == 0) m.rss_kb = std::atol(line.c_str() + 6);
  }
  return m;
}

namespace {

// Uniform in [lo, hi) from the raw generator (portable across standard libraries).
double Uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1.0p-53;
}

bool Finite(const TraceRow& r) {
  return r.x.q.allFinite() && r.x.qd.allFinite() && r.estimate.q.allFinite() && r.estimate.qd.allFinite() &&
         r.tau.allFinite() && r.ref.w.allFinite();
}

// The random requests, as a person might post them.
class Events {
 public:
  Events(const Session& s, unsigned seed) : rng_(seed), base_(s.gains()) {
    base_.K_phi = base_.K_phi_for(s.scenario().robot.n);
  }

  void fire(const Session& s, RequestQueue& q, SoakReport& r) {
    const double u = Uniform(rng_, 0., 1.);
    if (u < 0.35)
      toggle_joint(s, q, r);
    else if (u < 0.4)
      schedule(s, q, r);
    else if (u < 0.7)
      change_gains(q, r);
    else
      change_reference(s, q, r);
  }

 private:
  // Fail a random working joint, or repair a failed one; at most a third of the joints down at once.
  void toggle_joint(const Session& s, RequestQueue& q, SoakReport& r) {
    const int joints = s.scenario().robot.n - 1;
    int down = 0;
    for (int i = 0; i < joints; ++i) down += s.joint_failed(i) ? 1 : 0;
    const bool fail = down == 0 || (down < std::max(1, joints / 3) && Uniform(rng_, 0., 1.) < 0.5);
    std::vector<int> pick;
    for (int i = 0; i < joints; ++i)
      if (s.joint_failed(i) != fail) pick.push_back(i);
    if (pick.empty()) return;
    q.post(SetJointFailed{pick[static_cast<size_t>(rng_() % pick.size())], fail});
    ++(fail ? r.failures : r.repairs);
  }

  // A repair of a random failed joint a few seconds from now (the joints panel's schedule).
  void schedule(const Session& s, RequestQueue& q, SoakReport& r) {
    const int joints = s.scenario().robot.n - 1;
    std::vector<int> down;
    for (int i = 0; i < joints; ++i)
      if (s.joint_failed(i)) down.push_back(i);
    if (down.empty()) return;
    q.post(ScheduleFailure{down[static_cast<size_t>(rng_() % down.size())],
                           s.sim().time() + Uniform(rng_, 1., 10.), false});
    ++r.scheduled;
  }

  void change_gains(RequestQueue& q, SoakReport& r) {
    ControllerGains g = base_;
    const auto scale = [this](double k) { return k * std::exp2(Uniform(rng_, -1., 1.)); };
    for (int i = 0; i < 3; ++i) g.K_w1(i) = scale(g.K_w1(i)), g.K_w2(i) = scale(g.K_w2(i));
    for (Eigen::Index i = 0; i < g.K_phi.size(); ++i) g.K_phi(i) = scale(g.K_phi(i));
    q.post(SetGains{g});
    ++r.gain_changes;
  }

  // The operator's command, a steering target ahead of the head, or another scripted reference (each
  // restarted at the head by the Session).
  void change_reference(const Session& s, RequestQueue& q, SoakReport& r) {
    const double u = Uniform(rng_, 0., 1.);
    if (u < 0.4) {
      const OperatorCommand c{Uniform(rng_, 0.04, 0.1), Uniform(rng_, -0.1, 0.1)};
      q.post(s.operator_reference() ? Request(SetOperatorCommand{c}) : Request(UseOperator{c}));
      ++r.operator_changes;
    } else if (u < 0.6) {
      const Eigen::Vector3d w = s.head_pose();
      const double heading = w(2) + Uniform(rng_, -1., 1.), dist = Uniform(rng_, 0.5, 2.);
      q.post(SetTarget{w.head<2>() + dist * Eigen::Vector2d(std::cos(heading), std::sin(heading))});
      ++r.target_changes;
    } else {
      q.post(UseScripted{static_cast<int>(rng_() % s.sources().size())});
      ++r.scripted_changes;
    }
  }

  std::mt19937_64 rng_;
  ControllerGains base_;
};

}  // namespace

SoakReport RunSoak(const Scenario& s, const SoakOptions& o,
                   const std::function<void(const SoakReport&)>& progress) {
  SoakReport r;
  r.at_start = ReadMemory();
  Session session(s, RegisteredReferences());
  FrontEnd fe;
  fe.run.playing = true;
  fe.run.speed = 1.;
  RequestQueue q;
  Events events(session, o.seed);
  std::mt19937_64 timing(o.seed ^ 0x5eedULL);
  const auto wall0 = std::chrono::steady_clock::now();
  const double t_end = o.sim_hours * 3600. - 0.5 * s.plant.dt;
  const double unlimited = std::numeric_limits<double>::infinity();
  double next_event = o.event_period * Uniform(timing, 0.5, 1.5), next_report = 600.;
  while (session.sim().time() < t_end) {
    // The frame's requests are applied first, then the run advances by one frame of simulated time.
    AdvanceFrame(fe, session, q, std::min(o.frame_seconds, t_end + s.plant.dt - session.sim().time()),
                 unlimited);
    ++r.frames;
    const Simulation& now = session.sim();
    if (now.diverged()) break;
    if (now.steps() > 0 && !Finite(now.last_row())) {
      ++r.non_finite;
      break;
    }
    if (!r.after_minute.read() && now.time() >= 60.) r.after_minute = ReadMemory();
    if (r.history_full_at < 0. && session.history().size() + 1 >= session.history().capacity) {
      r.history_full = ReadMemory();
      r.history_full_at = now.time();
    }
    while (now.time() >= next_event) {
      events.fire(session, q, r);
      next_event += o.event_period * Uniform(timing, 0.5, 1.5);
    }
    if (progress && now.time() >= next_report) {
      r.sim_seconds = now.time();
      r.steps = now.steps();
      r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      progress(r);
      next_report += 600.;
    }
  }
  const Simulation& end = session.sim();
  r.at_end = ReadMemory();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.sim_seconds = end.time();
  r.steps = end.steps();
  r.plant_steps = end.steps() * end.substeps();
  r.diverged = end.diverged();
  r.divergence = end.divergence_message();
  const Metrics m = session.metrics();
  r.max_err_pos = m.get("max_err_pos");
  r.mean_err_pos = m.get("mean_err_pos");
  r.spool_rows = session.rows();
  return r;
}

}  // namespace snakesim
