#pragma once
// "Resume from here" (the timeline's G, session/timeline.h) without freezing the window. The run is rebuilt
// at control step k of the record in a Session of its own (the "resumed run"), never in the live one:
//   - from the latest keyframe at or before k (Session::keyframe_before: a full snapshot, restored bit for
//     bit), or, when the run has no keyframes (a plant, controller, estimator or reference that cannot be
//     copied: Simulation::snapshot), from t = 0 with the input log's prologue, as a fresh Session;
//   - then the logged inputs with keyframe step ≤ k_i < k are applied at their steps while it steps to k.
// In the background that runs on a thread of its own: it touches nothing of the live Session, whose record
// and state the window keeps drawing; progress and Cancel are atomics, read and set by the UI. When it has
// reached k, Session::poll_resume (the loop, between frames) hands its state to the live Session
// (Session::adopt), which keeps its record, history, keyframes and inputs before k: the same bits, by
// construction (tests/test_session_timeline.cpp compares them with a fresh run fed the same inputs).
// Cancel leaves the live Session as it was.
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "session/input_log.h"

namespace snakesim {

class Session;
struct SessionKeyframe;

struct ResumeProgress {
  long done = 0, total = 0;  // control steps resimulated, and to resimulate
  double elapsed_s = 0.;
  double eta_s = 0.;      // time left, from the rate so far
  double from_t = 0.;     // where the resimulation started [s] (a keyframe, or 0)
  double to_t = 0.;       // the instant resumed [s]
  bool from_keyframe = false;
};

class ResumeJob {
 public:
  // Prepares the resumed run of `live` at control step `step` (a keyframe restored, or a fresh start): fast,
  // on the caller's thread. background: the stepping runs on a thread from here on.
  ResumeJob(const Session& live, long step, double to_t, bool background);
  ~ResumeJob();  // cancels and joins
  ResumeJob(const ResumeJob&) = delete;
  ResumeJob& operator=(const ResumeJob&) = delete;

  void run();  // the stepping, on the caller's thread (the foreground job), until done or cancelled
  bool finished() const { return finished_.load(); }
  void cancel() { cancel_.store(true); }
  bool cancelled() const { return cancel_.load(); }
  ResumeProgress progress() const;
  Session& resumed() { return *run_; }
  const std::string& failure() const { return failure_; }  // the run diverged or threw before k

 private:
  std::unique_ptr<Session> run_;
  InputLog log_;
  std::size_t next_input_ = 0;
  long target_ = 0, start_ = 0;
  ResumeProgress info_;
  std::atomic<long> done_{0};
  std::atomic<bool> cancel_{false}, finished_{false};
  std::string failure_;
  std::chrono::steady_clock::time_point t0_;
  std::thread thread_;
};

}  // namespace snakesim
