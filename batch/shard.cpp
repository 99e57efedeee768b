#include "batch/shard.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.h"
#include "io/input_error.h"

namespace snakesim {

namespace {

namespace fs = std::filesystem;

bool ShardParseInt(const std::string& s, long* v) {
  if (s.empty() || s.size() > 9 ||
      !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  *v = std::stol(s);
  return true;
}

std::string ShardSlurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The lines of text, each with its '\n'.
std::vector<std::string> ShardLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start) + "\n");
      break;
    }
    lines.push_back(text.substr(start, end - start + 1));
    start = end + 1;
  }
  return lines;
}

}  // namespace

ShardSpec ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  long i = 0, n = 0;
  const bool parsed = slash != std::string::npos && ShardParseInt(text.substr(0, slash), &i) &&
                      ShardParseInt(text.substr(slash + 1), &n);
  if (!parsed || n < 1 || n > 100000 || i < 1 || i > n)
    throw InputError("--shard " + text +
                     ": expected I/N with whole numbers 1 <= I <= N <= 100000 (e.g. 2/4)");
  ShardSpec s;
  s.index = static_cast<int>(i);
  s.count = static_cast<int>(n);
  s.sharded = true;
  return s;
}

std::vector<int> ShardRuns(int total, const ShardSpec& shard) {
  std::vector<int> runs;
  for (int k = 0; k < total; ++k)
    if (!shard.sharded || k % shard.count == shard.index - 1) runs.push_back(k);
  return runs;
}

std::string ShardFingerprint(const std::vector<std::string>& items) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&h](unsigned char c) { h = (h ^ c) * 1099511628211ull; };
  for (const std::string& s : items) {
    for (char c : s) add(static_cast<unsigned char>(c));
    add(0);
  }
  return fmt::format("{:016x}", h);
}

void WriteShardManifest(const std::string& dir, const ShardManifest& m) {
  nlohmann::json j;
  j["command"] = m.command;
  j["shard"] = m.index;
  j["of"] = m.count;
  j["total_runs"] = m.total;
  j["fingerprint"] = m.fingerprint;
  j["runs"] = m.runs;
  nlohmann::json files = nlohmann::json::array();
  for (const auto& [name, header] : m.files) files.push_back({{"name", name}, {"header_lines", header}});
  j["files"] = files;
  j["meta"] = m.meta;
  WriteFileAtomically((fs::path(dir) / "shard.json").string(), j.dump(2) + "\n");
}

ShardManifest ReadShardManifest(const std::string& dir) {
  const fs::path p = fs::path(dir) / "shard.json";
  if (!fs::is_regular_file(p))
    throw InputError(dir + ": not a shard directory (no shard.json; write one with --shard I/N)");
  ShardManifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(ShardSlurp(p));
    m.command = j.at("command").get<std::string>();
    m.index = j.at("shard").get<int>();
    m.count = j.at("of").get<int>();
    m.total = j.at("total_runs").get<int>();
    m.fingerprint = j.at("fingerprint").get<std::string>();
    m.runs = j.at("runs").get<std::vector<int>>();
    for (const nlohmann::json& f : j.at("files"))
      m.files.emplace_back(f.at("name").get<std::string>(), f.at("header_lines").get<int>());
    m.meta = j.value("meta", nlohmann::json::object());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(p.string() + ": not a valid shard manifest (" + e.what() + ")");
  }
  for (const auto& [name, header] : m.files)
    if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos ||
        header < 0)
      throw InputError(p.string() + ": bad file entry '" + name + "'");
  return m;
}

std::string ShardResultsCsv(const std::vector<int>& runs, const std::vector<RunResult>& results) {
  std::string out = "run,wall_seconds,diverged,failed_joints";
  for (const std::string& k : MetricNames()) out += "," + k;
  out += ",divergence\n";
  for (size_t i = 0; i < runs.size() && i < results.size(); ++i) {
    const Metrics& m = results[i].metrics;
    std::string failed;
    for (int j : m.failed_joints) failed += (failed.empty() ? "" : ";") + std::to_string(j);
    out += fmt::format("{},{},{},{}", runs[i], results[i].wall_seconds, m.diverged ? 1 : 0, failed);
    for (const std::string& k : MetricNames()) out += fmt::format(",{}", m.get(k));
    std::string msg = m.divergence;
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    std::replace(msg.begin(), msg.end(), '\r', ' ');
    for (size_t p = 0; (p = msg.find('"', p)) != std::string::npos; p += 2) msg.insert(p, "\"");
    out += ",\"" + msg + "\"\n";
  }
  return out;
}

void ParseShardResultsCsv(const std::string& text, const std::string& file, std::vector<int>* runs,
                          std::vector<RunResult>* results) {
  const std::vector<std::string> lines = ShardLines(text);
  const std::string header = ShardResultsCsv({}, {});
  if (lines.empty() || lines[0] != header)
    throw InputError(file + ": not a shard's results file (its header differs)");
  const std::vector<std::string>& names = MetricNames();
  for (size_t l = 1; l < lines.size(); ++l) {
    std::string line = lines[l];
    if (!line.empty() && line.back() == '\n') line.pop_back();
    const std::string where = fmt::format("{}:{}", file, l + 1);
    const size_t quote = line.find(",\"");
    if (quote == std::string::npos || line.size() < quote + 3 || line.back() != '"')
      throw InputError(where + ": no quoted divergence field");
    std::string msg = line.substr(quote + 2, line.size() - quote - 3);
    for (size_t p = 0; (p = msg.find("\"\"", p)) != std::string::npos; ++p) msg.erase(p, 1);
    std::vector<std::string> f;
    std::stringstream ss(line.substr(0, quote));
    for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
    if (f.size() != 4 + names.size())
      throw InputError(
          fmt::format("{}: {} fields before divergence, expected {}", where, f.size(), 4 + names.size()));
    auto num = [&](const std::string& v) {
      if (v == "nan" || v == "-nan") return std::nan("");
      try {
        size_t used = 0;
        const double x = std::stod(v, &used);
        if (used == v.size()) return x;
      } catch (const std::exception&) {
      }
      throw InputError(where + ": '" + v + "' is not a number");
    };
    RunResult r;
    runs->push_back(static_cast<int>(num(f[0])));
    r.wall_seconds = num(f[1]);
    r.metrics.diverged = f[2] == "1";
    std::stringstream js(f[3]);
    for (std::string j; std::getline(js, j, ';');)
      r.metrics.failed_joints.push_back(static_cast<int>(num(j)));
    for (size_t k = 0; k < names.size(); ++k) r.metrics.set(names[k], num(f[4 + k]));
    r.metrics.divergence = msg;
    results->push_back(std::move(r));
  }
}

MergedShards MergeShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("merge: give at least one shard directory");
  std::vector<ShardManifest> ms;
  for (const std::string& d : dirs) ms.push_back(ReadShardManifest(d));
  const ShardManifest& m0 = ms[0];
  std::vector<int> owner(m0.total, -1), line_of(m0.total, -1);  // shard and line index of each run
  std::vector<int> seen(m0.count + 1, -1);
  for (size_t s = 0; s < ms.size(); ++s) {
    const ShardManifest& m = ms[s];
    if (m.command != m0.command || m.count != m0.count || m.total != m0.total ||
        m.fingerprint != m0.fingerprint || m.files != m0.files)
      throw InputError(fmt::format(
          "merge: {} is shard {}/{} of another run list ({} {}, {} runs) than {} ({} {}, {} runs)", dirs[s],
          m.index, m.count, m.command, m.fingerprint, m.total, dirs[0], m0.command, m0.fingerprint,
          m0.total));
    if (m.index < 1 || m.index > m.count) throw InputError(dirs[s] + ": shard.json: bad shard index");
    if (seen[m.index] >= 0)
      throw InputError(fmt::format("merge: shard {}/{} is given twice ({} and {})", m.index, m.count,
                                   dirs[seen[m.index]], dirs[s]));
    seen[m.index] = static_cast<int>(s);
    for (size_t i = 0; i < m.runs.size(); ++i) {
      const int k = m.runs[i];
      if (k < 0 || k >= m0.total || owner[k] >= 0)
        throw InputError(fmt::format("{}: shard.json: run {} is out of range or in two shards", dirs[s], k));
      owner[k] = static_cast<int>(s), line_of[k] = static_cast<int>(i);
    }
  }
  std::string missing;
  for (int i = 1; i <= m0.count; ++i)
    if (seen[i] < 0) missing += (missing.empty() ? "" : ", ") + fmt::format("{}/{}", i, m0.count);
  if (!missing.empty()) throw InputError("merge: missing shard(s) " + missing);
  for (int k = 0; k < m0.total; ++k)
    if (owner[k] < 0) throw InputError(fmt::format("merge: run {} is in no shard", k));

  MergedShards out;
  out.manifest = m0;
  out.manifest.index = 1;
  out.manifest.runs.clear();
  for (int k = 0; k < m0.total; ++k) out.manifest.runs.push_back(k);
  std::vector<std::string> order(m0.count);
  for (int i = 1; i <= m0.count; ++i) order[i - 1] = dirs[seen[i]];
  out.dirs = order;
  for (const auto& [name, header] : m0.files) {
    std::vector<std::vector<std::string>> lines(ms.size());
    for (size_t s = 0; s < ms.size(); ++s) {
      lines[s] = ShardLines(ShardSlurp(fs::path(dirs[s]) / name));
      if (lines[s].size() != static_cast<size_t>(header) + ms[s].runs.size())
        throw InputError(fmt::format("{}/{}: {} lines, expected {} header line(s) and {} run(s)", dirs[s],
                                     name, lines[s].size(), header, ms[s].runs.size()));
      for (int h = 0; h < header; ++h)
        if (lines[s][h] != lines[0][h])
          throw InputError(
              fmt::format("merge: {}/{} has another header than {}/{}", dirs[s], name, dirs[0], name));
    }
    std::string text;
    for (int h = 0; h < header; ++h) text += lines[0][h];
    for (int k = 0; k < m0.total; ++k) text += lines[owner[k]][header + line_of[k]];
    out.files[name] = std::move(text);
  }
  return out;
}

}  // namespace snakesim
