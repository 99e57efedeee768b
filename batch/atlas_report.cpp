#include "batch/atlas_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

namespace snakesim {

namespace {

std::string AtlasFileSafe(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  return out;
}

std::string AtlasQuoted(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "`" : ", `") + x + "`";
  return s;
}

std::string AtlasCell(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "–"; }

struct AtlasStat {
  double sum = 0.;
  int n = 0, tracked = 0, diverged = 0, finite = 0;
  void add(const AtlasRow& r) {
    const double e = r.metrics.get("mean_err_pos");
    ++n;
    tracked += r.tracked ? 1 : 0;
    diverged += r.metrics.diverged ? 1 : 0;
    if (std::isfinite(e)) sum += e, ++finite;
  }
  double mean() const { return finite == n && n > 0 ? sum / n : std::nan(""); }
  double rate() const { return n > 0 ? static_cast<double>(tracked) / n : std::nan(""); }
};

}  // namespace

AtlasReport MakeAtlasReport(const std::vector<AtlasRow>& rows, const AtlasReportMeta& m) {
  AtlasReport rep;
  std::vector<std::string> controllers;
  std::set<int> joint_set;
  std::set<double> time_set;
  std::set<unsigned> seed_set;
  bool pairs = false;
  for (const AtlasRow& r : rows) {
    if (std::find(controllers.begin(), controllers.end(), r.c.controller) == controllers.end())
      controllers.push_back(r.c.controller);
    seed_set.insert(r.c.seed);
    if (r.c.joints.size() == 1) joint_set.insert(r.c.joints[0]), time_set.insert(r.c.time);
    if (r.c.joints.size() == 2) pairs = true, time_set.insert(r.c.time);
  }
  const std::vector<int> joints(joint_set.begin(), joint_set.end());
  const std::vector<double> times(time_set.begin(), time_set.end());
  auto join_num = [](const auto& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + fmt::format("{}", x);
    return s;
  };
  std::string& md = rep.markdown;
  md += fmt::format("# Failure atlas: {}\n\n", m.name);
  md += fmt::format(
      "`{}`\n\n{} runs of `{}` ({} s each): the no-failure baseline and every single joint failing (passive "
      "from the failure time to the end){}, for joints {}, failure times {} s, seeds {} and controller(s) "
      "{}. "
      "A run is *tracked* when it did not diverge and its mean position error mean_err_pos (the time mean of "
      "‖p_h − p_h^r‖) is at most {} m. Every run's metrics are in [atlas.csv](atlas.csv).\n\n",
      m.command, rows.size(), m.file, m.duration, pairs ? " and every pair of them failing together" : "",
      join_num(joints), join_num(times), join_num(seed_set), AtlasQuoted(controllers), m.tracked_below);

  md +=
      "## Baseline (no failure)\n\n| controller | seeds | mean_err_pos [m] (mean over seeds) | min – max [m] "
      "| "
      "tracked | diverged |\n|---|---|---|---|---|---|\n";
  for (const std::string& c : controllers) {
    AtlasStat s;
    double lo = 1e300, hi = -1e300;
    for (const AtlasRow& r : rows)
      if (r.c.controller == c && r.c.joints.empty()) {
        s.add(r);
        const double e = r.metrics.get("mean_err_pos");
        if (std::isfinite(e)) lo = std::min(lo, e), hi = std::max(hi, e);
      }
    md += fmt::format("| {} | {} | {} | {} | {}/{} | {} |\n", c, s.n, AtlasCell(s.mean()),
                      lo <= hi ? AtlasCell(lo) + " – " + AtlasCell(hi) : "–", s.tracked, s.n, s.diverged);
  }
  md += "\n";

  for (const std::string& c : controllers) {
    md += fmt::format("## Controller `{}`\n\n", c);
    // Single failures: joint × time.
    std::map<std::pair<int, double>, AtlasStat> cell;
    std::map<int, AtlasStat> per_joint;
    for (const AtlasRow& r : rows)
      if (r.c.controller == c && r.c.joints.size() == 1)
        cell[{r.c.joints[0], r.c.time}].add(r), per_joint[r.c.joints[0]].add(r);
    if (!joints.empty()) {
      AtlasFigure err, ok;
      for (AtlasFigure* f : {&err, &ok}) {
        f->x_label = "failure time [s]";
        f->y_label = "failed joint (from the head)";
        for (double t : times) f->columns.push_back(fmt::format("{} s", t));
        for (int j : joints) f->rows.push_back(fmt::format("joint {}", j));
      }
      err.file = "fig/mean_err_pos_" + AtlasFileSafe(c) + ".png";
      err.title =
          fmt::format("{} ({}): mean position error, mean over {} seed(s)", m.name, c, seed_set.size());
      err.colorbar_label = "mean_err_pos [m]";
      ok.file = "fig/tracked_" + AtlasFileSafe(c) + ".png";
      ok.title = fmt::format("{} ({}): success rate over {} seed(s) (mean_err_pos <= {} m)", m.name, c,
                             seed_set.size(), m.tracked_below);
      ok.colorbar_label = "tracked fraction";
      ok.v_min = 0., ok.v_max = 1., ok.reverse = true, ok.format = "%.2f";
      for (int j : joints)
        for (double t : times) {
          const auto it = cell.find({j, t});
          err.values.push_back(it == cell.end() ? std::nan("") : it->second.mean());
          ok.values.push_back(it == cell.end() ? std::nan("") : it->second.rate());
        }
      md +=
          fmt::format("### Single failures\n\n![mean position error, {}]({})\n\n![success rate, {}]({})\n\n",
                      c, err.file, c, ok.file);
      md += "mean_err_pos [m], mean over seeds (tracked runs / seeds):\n\n| joint |";
      for (double t : times) md += fmt::format(" t = {} s |", t);
      md += "\n|---|";
      for (size_t i = 0; i < times.size(); ++i) md += "---|";
      md += "\n";
      for (int j : joints) {
        md += fmt::format("| {} |", j);
        for (double t : times) {
          const auto it = cell.find({j, t});
          md += it == cell.end() ? " – |"
                                 : fmt::format(" {} ({}/{}) |", AtlasCell(it->second.mean()),
                                               it->second.tracked, it->second.n);
        }
        md += "\n";
      }
      md += "\n";
      rep.figures.push_back(std::move(err));
      rep.figures.push_back(std::move(ok));
      // Ranking: most critical first (highest mean error; a NaN mean, from a non-finite error, first).
      std::vector<int> order = joints;
      auto key = [&](int j) {
        const double v = per_joint[j].mean();
        return std::isfinite(v) ? v : 1e300;
      };
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) > key(b); });
      md +=
          "### Most and least critical joints\n\n| rank | joint | mean_err_pos [m] (over times and seeds) | "
          "success rate | worst failure time [s] |\n|---|---|---|---|---|\n";
      for (size_t i = 0; i < order.size(); ++i) {
        const int j = order[i];
        double worst_t = std::nan(""), worst = -1.;
        for (double t : times) {
          const auto it = cell.find({j, t});
          if (it == cell.end()) continue;
          const double v = std::isfinite(it->second.mean()) ? it->second.mean() : 1e300;
          if (v > worst) worst = v, worst_t = t;
        }
        md += fmt::format("| {} | {} | {} | {:.0f} % | {} |\n", i + 1, j, AtlasCell(per_joint[j].mean()),
                          100. * per_joint[j].rate(),
                          std::isfinite(worst_t) ? fmt::format("{}", worst_t) : "–");
      }
      md += fmt::format("\nMost critical: joint {} ({} m); least critical: joint {} ({} m).\n\n",
                        order.front(), AtlasCell(per_joint[order.front()].mean()), order.back(),
                        AtlasCell(per_joint[order.back()].mean()));
    }
    if (pairs) {
      md += "### Pairs of failures\n\n";
      for (double t : times) {
        std::map<std::pair<int, int>, AtlasStat> pc;
        for (const AtlasRow& r : rows)
          if (r.c.controller == c && r.c.time == t && r.c.joints.size() == 2)
            pc[{r.c.joints[0], r.c.joints[1]}].add(r);
        AtlasFigure f;
        f.file = fmt::format("fig/pairs_{}_t{}.png", AtlasFileSafe(c), AtlasFileSafe(fmt::format("{}", t)));
        f.title = fmt::format("{} ({}): two joints failing at t = {} s, mean position error over {} seed(s)",
                              m.name, c, t, seed_set.size());
        f.x_label = "second failed joint";
        f.y_label = "first failed joint (diagonal: that joint alone)";
        f.colorbar_label = "mean_err_pos [m]";
        for (int j : joints) f.columns.push_back(std::to_string(j)), f.rows.push_back(std::to_string(j));
        for (int a : joints)
          for (int b : joints) {
            double v = std::nan("");
            if (a == b) {
              const auto it = cell.find({a, t});
              if (it != cell.end()) v = it->second.mean();
            } else {
              const auto it = pc.find({std::min(a, b), std::max(a, b)});
              if (it != pc.end()) v = it->second.mean();
            }
            f.values.push_back(v);
          }
        md += fmt::format("![pairs at t = {} s, {}]({})\n\n", t, c, f.file);
        // The worst pairs, as text.
        std::vector<std::pair<double, std::pair<int, int>>> ranked;
        for (const auto& [jj, s] : pc) ranked.push_back({std::isfinite(s.mean()) ? s.mean() : 1e300, jj});
        std::stable_sort(ranked.begin(), ranked.end(),
                         [](const auto& x, const auto& y) { return x.first > y.first; });
        md += fmt::format("Worst pairs at t = {} s:", t);
        for (size_t i = 0; i < ranked.size() && i < 5; ++i) {
          const AtlasStat& s = pc[ranked[i].second];
          md += fmt::format("{} joints {} + {} ({} m, {}/{} tracked)", i ? ";" : "", ranked[i].second.first,
                            ranked[i].second.second, AtlasCell(s.mean()), s.tracked, s.n);
        }
        md += ".\n\n";
        rep.figures.push_back(std::move(f));
      }
    }
  }
  return rep;
}

}  // namespace snakesim
