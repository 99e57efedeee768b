// Session keyframes (session/session.h): the Session's own state beside the Simulation's snapshot, taken
// between steps, and what a resume does with them (session/resume.h).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "session/resume.h"
#include "session/session.h"

namespace snakesim {

// What Session::step() and the requests read, besides the record, the history and the input log (which a
// resume keeps up to the instant it goes back to: they are the same bits there).
struct SessionKeyframe {
  long step = 0;
  double t = 0.;
  std::shared_ptr<const SimulationSnapshot> sim;
  Scenario scenario;
  ReferenceMode mode = ReferenceMode::kScripted;
  int source = 0;
  OperatorCommand op_cmd;
  std::function<std::unique_ptr<Reference>()> make_scripted;
  std::vector<int> pending;
  std::vector<FailureMode> pending_mode;
  std::vector<ScheduledFailure> schedule;
  std::optional<ControllerGains> live_gains;
  std::optional<double> live_period;
  ControllerGains built_gains;
  bool gains_supported = false;
  bool fade_on_stop = true;
  double serpenoid_fade = 1., applied_fade = 1.;
  MetricsAccumulator metrics;
  std::optional<Perturbation> drag;
  double next_record_t = 0.;
};

std::size_t Session::keyframe_count() const { return keyframes_.size(); }

void Session::take_keyframe() {
  next_keyframe_t_ = options_.keyframe_period > 0. ? sim_->time() + options_.keyframe_period : 1e300;
  if (!record_ || options_.keyframe_period <= 0.) return;
  auto k = std::make_shared<SessionKeyframe>();
  k->sim = sim_->snapshot();
  keyframes_supported_ = k->sim != nullptr;
  if (!k->sim) return;
  k->step = sim_->steps();
  k->t = sim_->time();
  k->scenario = scenario_;
  k->mode = mode_;
  k->source = source_;
  k->op_cmd = op_cmd_;
  k->make_scripted = make_scripted_;
  k->pending = pending_;
  k->pending_mode = pending_mode_;
  k->schedule = schedule_;
  k->live_gains = live_gains_;
  k->live_period = live_period_;
  k->built_gains = built_gains_;
  k->gains_supported = gains_supported_;
  k->fade_on_stop = fade_on_stop_;
  k->serpenoid_fade = serpenoid_fade_;
  k->applied_fade = applied_fade_;
  k->metrics = metrics_;
  k->drag = drag_;
  k->next_record_t = next_record_t_;
  keyframes_.push_back(std::move(k));
  // Thinning: every keyframe of the last keyframe_dense_s, one per 10 s before (the first of each 10 s),
  // so that a long session keeps about dense / period + t / 10 of them.
  const double old = keyframes_.back()->t - options_.keyframe_dense_s;
  const auto first_dense = std::lower_bound(keyframes_.begin(), keyframes_.end(), old,
                                            [](const auto& a, double t) { return a->t < t; });
  const std::size_t i = static_cast<std::size_t>(first_dense - keyframes_.begin());
  if (i >= 2) {
    const auto bucket = [](double t) { return std::floor(t / 10. + 1e-9); };
    if (bucket(keyframes_[i - 1]->t) == bucket(keyframes_[i - 2]->t))
      keyframes_.erase(keyframes_.begin() + static_cast<long>(i - 1));
  }
  // Before the record's start (its cap dropped rows) only the latest one is of use.
  if (record_->first_row() > 0) {
    long first_step = 0;
    std::vector<double> v(row_values_.size());
    if (record_->read(record_->first_row(), &first_step, v.data()))
      while (keyframes_.size() > 1 && keyframes_[1]->step <= first_step) keyframes_.erase(keyframes_.begin());
  }
}

const SessionKeyframe* Session::keyframe_before(long step) const {
  const auto it = std::upper_bound(keyframes_.begin(), keyframes_.end(), step,
                                   [](long s, const auto& k) { return s < k->step; });
  return it == keyframes_.begin() ? nullptr : std::prev(it)->get();
}

void Session::restore_keyframe(const SessionKeyframe& k) {
  sim_->restore(*k.sim);
  scenario_ = k.scenario;
  mode_ = k.mode;
  source_ = k.source;
  op_cmd_ = k.op_cmd;
  // In operator mode the Simulation's reference is the operator's (use_operator, rebuild).
  op_ = mode_ == ReferenceMode::kOperator ? static_cast<OperatorReference*>(&sim_->reference()) : nullptr;
  make_scripted_ = k.make_scripted;
  pending_ = k.pending;
  pending_mode_ = k.pending_mode;
  schedule_ = k.schedule;
  live_gains_ = k.live_gains;
  live_period_ = k.live_period;
  built_gains_ = k.built_gains;
  gains_supported_ = k.gains_supported;
  fade_on_stop_ = k.fade_on_stop;
  serpenoid_fade_ = k.serpenoid_fade;
  applied_fade_ = k.applied_fade;
  metrics_ = k.metrics;
  drag_ = k.drag;
  next_record_t_ = k.next_record_t;
  carry_ = 0.;
}

void Session::adopt(Session& r) {
  const long k = r.sim_->steps();
  std::swap(sim_, r.sim_);
  scenario_ = r.scenario_;
  mode_ = r.mode_;
  source_ = r.source_;
  op_cmd_ = r.op_cmd_;
  op_ = r.op_;
  r.op_ = nullptr;
  make_scripted_ = r.make_scripted_;
  pending_ = r.pending_;
  pending_mode_ = r.pending_mode_;
  schedule_ = r.schedule_;
  live_gains_ = r.live_gains_;
  live_period_ = r.live_period_;
  built_gains_ = r.built_gains_;
  gains_supported_ = r.gains_supported_;
  fade_on_stop_ = r.fade_on_stop_;
  serpenoid_fade_ = r.serpenoid_fade_;
  applied_fade_ = r.applied_fade_;
  metrics_ = r.metrics_;
  drag_ = r.drag_;
  next_record_t_ = r.next_record_t_;
  carry_ = 0.;
  // The record, the history, the keyframes and the inputs up to step k are what the resumed run made too.
  if (record_) {
    long lo = record_->first_row(), hi = record_->rows();  // the first row of a step ≥ k
    std::vector<double> v(row_values_.size());
    while (lo < hi) {
      const long mid = lo + (hi - lo) / 2;
      long step = 0;
      if (record_->read(mid, &step, v.data()) && step < k)
        lo = mid + 1;
      else
        hi = mid;
    }
    record_->truncate(lo);
  }
  history_.truncate_from(sim_->time());
  diagnosis_events_.truncate_to(sim_->last_row());
  while (!keyframes_.empty() && keyframes_.back()->step > k) keyframes_.pop_back();
  // The keyframes' grid goes on from the last one kept.
  next_keyframe_t_ = sim_->time();
  if (!keyframes_.empty() && options_.keyframe_period > 0.) {
    const double t0 = keyframes_.back()->t, p = options_.keyframe_period;
    next_keyframe_t_ = t0 + p * std::max(1., std::ceil((sim_->time() - t0) / p - 1e-9));
  }
  log_.inputs.erase(std::remove_if(log_.inputs.begin(), log_.inputs.end(),
                                   [k](const LoggedInput& in) { return in.step >= k; }),
                    log_.inputs.end());
}

}  // namespace snakesim

namespace snakesim {

std::string Session::begin_resume(long row, bool background) {
  if (resume_) return "not applied: a resume is running (Cancel stops it)";
  if (rows() == 0) return "not applied: nothing recorded yet";
  row = std::clamp(row, first_row(), rows() - 1);
  std::vector<double> v(row_values_.size());
  long step = 0;
  if (!read_record(row, v.data(), &step)) return "not applied: the record cannot be read";
  resume_ = std::make_unique<ResumeJob>(*this, step, v[0], background);
  if (!background) {
    resume_->run();
    return poll_resume();
  }
  const ResumeProgress p = resume_->progress();
  return fmt::format("resuming from t = {:.3f} s: {} control steps to resimulate from {} (t = {:.3f} s)",
                     p.to_t, p.total, p.from_keyframe ? "a keyframe" : "the start", p.from_t);
}

ResumeProgress Session::resume_progress() const { return resume_ ? resume_->progress() : ResumeProgress{}; }

void Session::cancel_resume() {
  if (resume_) resume_->cancel();
}

std::string Session::poll_resume() {
  if (!resume_ || !resume_->finished()) return "";
  const std::unique_ptr<ResumeJob> job = std::move(resume_);
  const ResumeProgress p = job->progress();
  if (job->cancelled())
    return fmt::format("resume cancelled: the run is as it was (t = {:.3f} s)", sim_->time());
  if (!job->failure().empty()) return "resume failed: " + job->failure();
  adopt(job->resumed());
  return fmt::format(
      "resumed from t = {:.3f} s ({} control steps resimulated from {} at t = {:.3f} s in {:.2f} s)",
      sim_->time(), p.done, p.from_keyframe ? "a keyframe" : "the start", p.from_t, p.elapsed_s);
}

}  // namespace snakesim
