#include "batch/atlas_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "batch/atlas_detection.h"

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

template <class V>
std::string JoinNumbers(const V& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + fmt::format("{}", x);
  return s;
}

struct AtlasStat {
  double sum = 0.;
  int n = 0, tracked = 0, recovered = 0, diverged = 0, finite = 0;
  void add(const AtlasRow& r) {
    const double e = r.metrics.get("mean_err_pos");
    ++n;
    tracked += r.tracked ? 1 : 0;
    recovered += r.recovered ? 1 : 0;
    diverged += r.metrics.diverged ? 1 : 0;
    if (std::isfinite(e)) sum += e, ++finite;
  }
  double mean() const { return finite == n && n > 0 ? sum / n : std::nan(""); }
  double rate() const { return n > 0 ? static_cast<double>(tracked) / n : std::nan(""); }
  double recovered_rate() const { return n > 0 ? static_cast<double>(recovered) / n : std::nan(""); }
  bool cell_recovered() const { return CellRecovers(recovered, n); }
};

// What the rows cover: controllers in order of appearance, modes likewise, joints, times and seeds sorted.
struct AtlasAxes {
  std::vector<std::string> controllers, modes;
  std::vector<std::string> detectors;  // {""} for an atlas without --detectors
  bool with_detectors = false;
  std::vector<int> joints;
  std::vector<double> times;
  std::set<unsigned> seeds;
  bool pairs = false;
};

AtlasAxes AxesOf(const std::vector<AtlasRow>& rows) {
  AtlasAxes a;
  std::set<int> joints;
  std::set<double> times;
  auto add_unique = [](std::vector<std::string>& v, const std::string& x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  for (const AtlasRow& r : rows) {
    add_unique(a.controllers, r.c.controller);
    add_unique(a.detectors, r.c.detector);
    a.with_detectors = a.with_detectors || !r.c.detector.empty();
    a.seeds.insert(r.c.seed);
    if (r.c.joints.empty()) continue;
    add_unique(a.modes, r.c.mode);
    times.insert(r.c.time);
    if (r.c.joints.size() == 1) joints.insert(r.c.joints[0]);
    if (r.c.joints.size() == 2) a.pairs = true;
  }
  a.joints.assign(joints.begin(), joints.end());
  a.times.assign(times.begin(), times.end());
  return a;
}

// The rows of one controller and detector (a section of atlas.md; the detector "" without --detectors).
struct AtlasGroup {
  std::string controller, detector;
  bool has(const AtlasRow& r) const { return r.c.controller == controller && r.c.detector == detector; }
  std::string label() const { return detector.empty() ? controller : controller + ", " + detector; }
  std::string file() const {
    return AtlasFileSafe(controller) + (detector.empty() ? "" : "_" + AtlasFileSafe(detector));
  }
};

std::vector<AtlasGroup> GroupsOf(const AtlasAxes& a) {
  std::vector<AtlasGroup> g;
  for (const std::string& c : a.controllers)
    for (const std::string& d : a.detectors) g.push_back(AtlasGroup{c, d});
  return g;
}

// The suffix of a figure's file for a mode ("" for free, so that a free-only atlas keeps its file names).
std::string ModeSuffix(const std::string& mode) { return mode == "free" ? "" : "_" + AtlasFileSafe(mode); }

using CellMap = std::map<std::pair<int, double>, AtlasStat>;

CellMap SingleCells(const std::vector<AtlasRow>& rows, const AtlasGroup& g, const std::string& mode) {
  CellMap cell;
  for (const AtlasRow& r : rows)
    if (g.has(r) && r.c.mode == mode && r.c.joints.size() == 1) cell[{r.c.joints[0], r.c.time}].add(r);
  return cell;
}

void AtlasIntro(std::string& md, const std::vector<AtlasRow>& rows, const AtlasReportMeta& m,
                const AtlasAxes& a) {
  md += fmt::format("# Failure atlas: {}\n\n", m.name);
  md += fmt::format(
      "`{}`\n\n{} runs of `{}` ({} s each): the no-failure baseline and every single joint failing (from the "
      "failure time to the end){}, for joints {}, failure times {} s, failure mode(s) {}, seeds {} and "
      "controller(s) {}. A run is *tracked* when it did not diverge and its mean position error mean_err_pos "
      "(the time mean of ‖p_h − p_h^r‖) is at most {} m. It is *recovered* when it did not diverge and its "
      "mean position error after the failure (mean_err_pos_after_failure) is at most {} × the same seed's "
      "healthy run's over the same time; a cell (joint, failure time, mode) is recovered when at least 70 % "
      "of its seeds' runs are. Every run's metrics are in [atlas.csv](atlas.csv).\n\n",
      m.command, rows.size(), m.file, m.duration, a.pairs ? " and every pair of them failing together" : "",
      JoinNumbers(a.joints), JoinNumbers(a.times), AtlasQuoted(a.modes), JoinNumbers(a.seeds),
      AtlasQuoted(a.controllers), m.tracked_below, m.recovered_within);
  if (a.with_detectors)
    md += fmt::format(
        "Each run with diagnosis.detector in {} (docs/scenarios.md), each detector with its own healthy "
        "baselines; the detection tables below count, per joint, the runs whose first declaration after the "
        "failure named the failed joint and mode (detect_delay, detected_joint, detected_mode, false_alarms "
        "in atlas.csv).\n\n",
        AtlasQuoted(a.detectors));
}

void AtlasBaseline(std::string& md, const std::vector<AtlasRow>& rows, const AtlasAxes& a) {
  const bool d = a.with_detectors;
  md += std::string("## Baseline (no failure)\n\n| controller | ") + (d ? "detector | " : "") +
        "seeds | mean_err_pos [m] (mean over seeds) | min – max [m] | tracked | diverged |" +
        (d ? " runs with a false alarm |" : "") + "\n|---|---|---|---|---|---|" + (d ? "---|---|" : "") +
        "\n";
  for (const AtlasGroup& g : GroupsOf(a)) {
    AtlasStat s;
    double lo = 1e300, hi = -1e300;
    for (const AtlasRow& r : rows)
      if (g.has(r) && r.c.joints.empty()) {
        s.add(r);
        const double e = r.metrics.get("mean_err_pos");
        if (std::isfinite(e)) lo = std::min(lo, e), hi = std::max(hi, e);
      }
    md += fmt::format("| {} |{} {} | {} | {} | {}/{} | {} |{}\n", g.controller,
                      d ? " " + g.detector + " |" : "", s.n, AtlasCell(s.mean()),
                      lo <= hi ? AtlasCell(lo) + " – " + AtlasCell(hi) : "–", s.tracked, s.n, s.diverged,
                      d ? " " + AtlasBaselineAlarms(rows, g.controller, g.detector) + " |" : "");
  }
  md += "\n";
}

// Recovered cells per controller and mode (single failures), the count the tuning targets.
void AtlasRecoveredSummary(std::string& md, const std::vector<AtlasRow>& rows, const AtlasReportMeta& m,
                           const AtlasAxes& a) {
  if (a.joints.empty()) return;
  md += fmt::format(
      "## Recovered cells\n\nSingle failures (joint × failure time), per controller and mode: a cell is "
      "recovered when at least 70 % of its {} seed(s) recover (mean error after the failure within {} × "
      "the healthy run's).\n\n"
      "| controller |{} mode | recovered cells | cells | recovered runs | tracked runs |\n"
      "|---|---|---|---|---|---|{}\n",
      a.seeds.size(), m.recovered_within, a.with_detectors ? " detector |" : "",
      a.with_detectors ? "---|" : "");
  for (const AtlasGroup& g : GroupsOf(a))
    for (const std::string& mode : a.modes) {
      const CellMap cell = SingleCells(rows, g, mode);
      int cells = 0, recovered = 0, runs = 0, rec_runs = 0, tracked = 0;
      for (const auto& [key, s] : cell) {
        ++cells, recovered += s.cell_recovered() ? 1 : 0;
        runs += s.n, rec_runs += s.recovered, tracked += s.tracked;
      }
      md += fmt::format("| {} |{} {} | {} | {} | {}/{} | {}/{} |\n", g.controller,
                        a.with_detectors ? " " + g.detector + " |" : "", mode, recovered, cells, rec_runs,
                        runs, tracked, runs);
    }
  md += "\n";
}

// Most critical first: the most diverged runs, then the highest mean error (a NaN mean, from a non-finite
// error, first). A diverged run's mean error covers only the time before it stopped, so it ranks by its
// divergence, not by that error.
void AtlasRanking(std::string& md, const CellMap& cell, const AtlasAxes& a, const std::string& mode) {
  std::map<int, AtlasStat> per_joint;
  for (const auto& [key, s] : cell) {
    AtlasStat& p = per_joint[key.first];
    p.sum += s.sum, p.n += s.n, p.tracked += s.tracked, p.recovered += s.recovered;
    p.diverged += s.diverged, p.finite += s.finite;
  }
  std::vector<int> order = a.joints;
  auto key = [&](int j) {
    const double v = per_joint[j].mean();
    return std::isfinite(v) ? v : 1e300;
  };
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    const int dx = per_joint[x].diverged, dy = per_joint[y].diverged;
    return dx != dy ? dx > dy : key(x) > key(y);
  });
  md += fmt::format(
      "#### Most and least critical joints (mode `{}`)\n\n| rank | joint | mean_err_pos [m] (over times and "
      "seeds) | success rate | recovered runs | diverged runs | worst failure time [s] |\n"
      "|---|---|---|---|---|---|---|\n",
      mode);
  for (size_t i = 0; i < order.size(); ++i) {
    const int j = order[i];
    double worst_t = std::nan(""), worst = -1.;
    for (double t : a.times) {
      const auto it = cell.find({j, t});
      if (it == cell.end()) continue;
      const double v =
          it->second.diverged * 1e200 + (std::isfinite(it->second.mean()) ? it->second.mean() : 1e100);
      if (v > worst) worst = v, worst_t = t;
    }
    md += fmt::format("| {} | {} | {} | {:.0f} % | {:.0f} % | {} | {} |\n", i + 1, j,
                      AtlasCell(per_joint[j].mean()), 100. * per_joint[j].rate(),
                      100. * per_joint[j].recovered_rate(), per_joint[j].diverged,
                      std::isfinite(worst_t) ? fmt::format("{}", worst_t) : "–");
  }
  const auto what = [&](int j) {
    const int dv = per_joint[j].diverged;
    return AtlasCell(per_joint[j].mean()) + " m" + (dv ? fmt::format(", {} diverged", dv) : "");
  };
  md += fmt::format("\nMost critical ({}): joint {} ({}); least critical: joint {} ({}).\n\n", mode,
                    order.front(), what(order.front()), order.back(), what(order.back()));
}

// The two heatmaps of one controller and mode: mean error and success rate.
void AtlasSingleFigures(AtlasReport& rep, const CellMap& cell, const AtlasReportMeta& m, const AtlasAxes& a,
                        const AtlasGroup& g, const std::string& mode) {
  const std::string c = g.label();
  AtlasFigure err, ok;
  for (AtlasFigure* f : {&err, &ok}) {
    f->x_label = "failure time [s]";
    f->y_label = "failed joint (from the head)";
    for (double t : a.times) f->columns.push_back(fmt::format("{} s", t));
    for (int j : a.joints) f->rows.push_back(fmt::format("joint {}", j));
  }
  const std::string suffix = g.file() + ModeSuffix(mode);
  err.file = "fig/mean_err_pos_" + suffix + ".png";
  err.title =
      fmt::format("{} ({}, {}): mean position error, mean over {} seed(s)", m.name, c, mode, a.seeds.size());
  err.colorbar_label = "mean_err_pos [m]";
  ok.file = "fig/tracked_" + suffix + ".png";
  ok.title = fmt::format("{} ({}, {}): success rate over {} seed(s) (mean_err_pos <= {} m)", m.name, c, mode,
                         a.seeds.size(), m.tracked_below);
  ok.colorbar_label = "tracked fraction";
  ok.v_min = 0., ok.v_max = 1., ok.reverse = true, ok.format = "%.2f";
  for (int j : a.joints)
    for (double t : a.times) {
      const auto it = cell.find({j, t});
      err.values.push_back(it == cell.end() ? std::nan("") : it->second.mean());
      ok.values.push_back(it == cell.end() ? std::nan("") : it->second.rate());
    }
  rep.markdown += fmt::format("![mean position error, {}, {}]({})\n\n![success rate, {}, {}]({})\n\n", c,
                              mode, err.file, c, mode, ok.file);
  rep.figures.push_back(std::move(err));
  rep.figures.push_back(std::move(ok));
}

void AtlasSingles(AtlasReport& rep, const std::vector<AtlasRow>& rows, const AtlasReportMeta& m,
                  const AtlasAxes& a, const AtlasGroup& g, const std::string& mode) {
  const CellMap cell = SingleCells(rows, g, mode);
  std::string& md = rep.markdown;
  md += fmt::format("### Single failures, mode `{}`\n\n", mode);
  AtlasSingleFigures(rep, cell, m, a, g, mode);
  md += "mean_err_pos [m], mean over seeds (tracked runs / seeds; R: the cell is recovered):\n\n| joint |";
  for (double t : a.times) md += fmt::format(" t = {} s |", t);
  md += "\n|---|";
  for (size_t i = 0; i < a.times.size(); ++i) md += "---|";
  md += "\n";
  for (int j : a.joints) {
    md += fmt::format("| {} |", j);
    for (double t : a.times) {
      const auto it = cell.find({j, t});
      md += it == cell.end()
                ? " – |"
                : fmt::format(" {} ({}/{}){} |", AtlasCell(it->second.mean()), it->second.tracked,
                              it->second.n, it->second.cell_recovered() ? " R" : "");
    }
    md += "\n";
  }
  md += "\n";
  AtlasRanking(md, cell, a, mode);
  if (!g.detector.empty()) md += AtlasDetectionTable(rows, g.controller, g.detector, mode, a.joints);
}

void AtlasPairs(AtlasReport& rep, const std::vector<AtlasRow>& rows, const AtlasReportMeta& m,
                const AtlasAxes& a, const AtlasGroup& g, const std::string& mode) {
  std::string& md = rep.markdown;
  md += fmt::format("### Pairs of failures, mode `{}`\n\n", mode);
  const CellMap cell = SingleCells(rows, g, mode);
  const std::string c = g.label();
  for (double t : a.times) {
    std::map<std::pair<int, int>, AtlasStat> pc;
    for (const AtlasRow& r : rows)
      if (g.has(r) && r.c.mode == mode && r.c.time == t && r.c.joints.size() == 2)
        pc[{r.c.joints[0], r.c.joints[1]}].add(r);
    AtlasFigure f;
    f.file = fmt::format("fig/pairs_{}{}_t{}.png", g.file(), ModeSuffix(mode),
                         AtlasFileSafe(fmt::format("{}", t)));
    f.title = fmt::format("{} ({}, {}): two joints failing at t = {} s, mean position error over {} seed(s)",
                          m.name, c, mode, t, a.seeds.size());
    f.x_label = "second failed joint";
    f.y_label = "first failed joint (diagonal: that joint alone)";
    f.colorbar_label = "mean_err_pos [m]";
    for (int j : a.joints) f.columns.push_back(std::to_string(j)), f.rows.push_back(std::to_string(j));
    for (int x : a.joints)
      for (int y : a.joints) {
        double v = std::nan("");
        const auto it1 = cell.find({x, t});
        const auto it2 = pc.find({std::min(x, y), std::max(x, y)});
        if (x == y && it1 != cell.end()) v = it1->second.mean();
        if (x != y && it2 != pc.end()) v = it2->second.mean();
        f.values.push_back(v);
      }
    md += fmt::format("![pairs at t = {} s, {}, {}]({})\n\n", t, c, mode, f.file);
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

}  // namespace

AtlasReport MakeAtlasReport(const std::vector<AtlasRow>& rows, const AtlasReportMeta& m) {
  AtlasReport rep;
  const AtlasAxes a = AxesOf(rows);
  AtlasIntro(rep.markdown, rows, m, a);
  AtlasBaseline(rep.markdown, rows, a);
  AtlasRecoveredSummary(rep.markdown, rows, m, a);
  for (const AtlasGroup& g : GroupsOf(a)) {
    rep.markdown += g.detector.empty()
                        ? fmt::format("## Controller `{}`\n\n", g.controller)
                        : fmt::format("## Controller `{}`, detector `{}`\n\n", g.controller, g.detector);
    for (const std::string& mode : a.modes)
      if (!a.joints.empty()) AtlasSingles(rep, rows, m, a, g, mode);
    if (a.pairs)
      for (const std::string& mode : a.modes) AtlasPairs(rep, rows, m, a, g, mode);
  }
  return rep;
}

}  // namespace snakesim
