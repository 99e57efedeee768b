#pragma once
// Progress of a long command on the terminal: one line on stderr, rewritten in place ("\r"), shown only
// when stderr is a terminal (isatty(2)); redirected to a file or a pipe, a command stays quiet. The line is
// cleared when the Progress is destroyed.
#include <string>

namespace snakesim::app {

class Progress {
 public:
  // what: "run case1_right_turn", "sweep", … . delay_s: show nothing before this much wall time has passed
  // (quick commands never print it).
  explicit Progress(std::string what, double delay_s = 0.);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool enabled() const { return enabled_; }
  // Simulated time done of total [s] (`run`, `render`): "run x: t = 12.0 / 100 s (12%), 3 s, ~22 s left".
  void time(double t, double total);
  // Runs done of total (`sweep`, `table`, `atlas`, `reproduce`): "sweep: 3/20 runs done, 5 s, 0.6 runs/s,
  // ~28 s left".
  void count(int done, int total);
  void clear();  // removes the line (before printing something else)

 private:
  bool due();
  void show(const std::string& line);
  std::string what_;
  bool enabled_ = false, shown_ = false;
  double start_ = 0., last_ = -1., delay_ = 0.;
};

}  // namespace snakesim::app
