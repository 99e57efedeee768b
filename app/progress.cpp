#include "app/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>

namespace snakesim::app {

namespace {
double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
std::mutex g_mutex;  // count() is called from worker threads
std::string Left(double elapsed, double fraction) {
  if (!(fraction > 0.01) || fraction >= 1.) return "";
  return fmt::format(", ~{:.0f} s left", elapsed * (1. - fraction) / fraction);
}
}  // namespace

Progress::Progress(std::string what, double delay_s)
    : what_(std::move(what)), enabled_(::isatty(2) == 1), start_(Now()), delay_(delay_s) {}

Progress::~Progress() { clear(); }

void Progress::clear() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (shown_) std::fputs("\r\033[K", stderr), std::fflush(stderr);
  shown_ = false;
}

bool Progress::due() {
  if (!enabled_) return false;
  const double now = Now();
  if (now - start_ < delay_ || (last_ >= 0. && now - last_ < 0.25)) return false;
  last_ = now;
  return true;
}

void Progress::show(const std::string& line) {
  std::fputs(("\r\033[K" + line).c_str(), stderr);
  std::fflush(stderr);
  shown_ = true;
}

void Progress::time(double t, double total) {
  if (!due()) return;
  const double e = Now() - start_, f = total > 0. ? t / total : 0.;
  show(fmt::format("{}: t = {:.1f} / {:.1f} s ({:.0f}%), {:.0f} s{}", what_, t, total, 100. * f, e,
                   Left(e, f)));
}

void Progress::count(int done, int total) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!enabled_) return;
  const double now = Now();
  if (done < total && last_ >= 0. && now - last_ < 0.25) return;
  last_ = now;
  const double e = now - start_, f = total > 0 ? static_cast<double>(done) / total : 0.;
  show(fmt::format("{}: {}/{} runs done, {:.0f} s, {:.2g} runs/s{}", what_, done, total, e,
                   e > 0. ? done / e : 0., Left(e, f)));
}

}  // namespace snakesim::app
