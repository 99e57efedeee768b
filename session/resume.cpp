#include "session/resume.h"

#include <fmt/format.h>

#include <algorithm>

#include "session/requests.h"
#include "session/session.h"

namespace snakesim {

ResumeJob::ResumeJob(const Session& live, long step, double to_t, bool background)
    : log_(live.input_log()), target_(step), t0_(std::chrono::steady_clock::now()) {
  SessionOptions o = live.options();
  o.record = false;  // the live Session's record already holds these rows
  std::vector<ScriptedSource> offered;
  for (std::size_t i = 1; i < live.sources().size(); ++i) offered.push_back(live.sources()[i]);
  const SessionKeyframe* k = live.keyframe_before(step);
  if (k) {
    run_ = std::make_unique<Session>(live.scenario(), offered, o);
    run_->restore_keyframe(*k);
    info_.from_keyframe = true;
  } else {
    // As if a Session had just been constructed with the log's scenario: its prologue at step 0.
    run_ = std::make_unique<Session>(log_.scenario, offered, o);
    RequestQueue q;
    q.items = log_.prologue;
    ApplyRequests(*run_, q);
  }
  start_ = run_->sim().steps();
  info_.from_t = run_->sim().time();
  info_.to_t = to_t;
  info_.total = std::max(0L, target_ - start_);
  while (next_input_ < log_.inputs.size() && log_.inputs[next_input_].step < start_) ++next_input_;
  if (background) thread_ = std::thread([this] { run(); });
}

ResumeJob::~ResumeJob() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

void ResumeJob::run() {
  try {
    RequestQueue q;
    for (long step = run_->sim().steps(); step < target_ && !cancel_.load(std::memory_order_relaxed); ++step) {
      for (; next_input_ < log_.inputs.size() && log_.inputs[next_input_].step <= step; ++next_input_)
        q.post(log_.inputs[next_input_].request);
      if (!q.empty()) ApplyRequests(*run_, q);
      if (!run_->step()) {
        failure_ = fmt::format("the run diverged at t = {:.3f} s while resimulating: {}", run_->sim().time(),
                               run_->sim().divergence_message());
        break;
      }
      done_.store(step + 1 - start_, std::memory_order_relaxed);
    }
  } catch (const std::exception& e) {
    failure_ = e.what();
  }
  finished_.store(true);
}

ResumeProgress ResumeJob::progress() const {
  ResumeProgress p = info_;
  p.done = done_.load(std::memory_order_relaxed);
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  p.eta_s = p.done > 0 ? p.elapsed_s * static_cast<double>(p.total - p.done) / static_cast<double>(p.done) : 0.;
  return p;
}

}  // namespace snakesim
