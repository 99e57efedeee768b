#include "io/json_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace snakesim {

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {
constexpr size_t kShownMax = 60;

// Compact JSON text of v, stopping once past kShownMax characters and at depth 8: a value may be nested a
// million levels deep (dump() recurses through every level and overflows the stack) or hold a whole file.
void Brief(const nlohmann::json& v, std::string& out, int depth) {
  if (!v.is_structured()) {
    out += v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return;
  }
  const bool array = v.is_array();
  if (depth >= 8 && !v.empty()) {
    out += array ? "[...]" : "{...}";
    return;
  }
  out += array ? '[' : '{';
  for (auto it = v.begin(); it != v.end() && out.size() <= kShownMax; ++it) {
    if (it != v.begin()) out += ',';
    if (!array)
      out += nlohmann::json(it.key()).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + ':';
    Brief(*it, out, depth + 1);
  }
  out += array ? ']' : '}';
}

std::string Clip(const std::string& s) {
  if (s.size() <= kShownMax) return s;
  size_t cut = kShownMax - 3;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 char
  return s.substr(0, cut) + "...";
}

std::string Shown(const nlohmann::json& v) {
  std::string s;
  Brief(v, s, 0);
  return Clip(s);
}
std::string Num(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}
}  // namespace

JsonReader::JsonReader(const nlohmann::json& j, std::string path, std::string file)
    : j_(j), path_(std::move(path)), file_(std::move(file)) {
  if (!j_.is_object()) {
    throw InputError(file_ + ": " + (path_.empty() ? std::string("the file") : path_) + " = " + Shown(j_) +
                     ": must be a JSON object");
  }
}

void JsonReader::fail(const std::string& key, const std::string& what) const {
  std::string msg = file_ + ": " + key_path(key);
  if (j_.contains(key)) msg += " = " + Shown(j_.at(key));
  throw InputError(msg + ": " + what);
}

const nlohmann::json& JsonReader::at(const std::string& key) { return j_.at(key); }

double JsonReader::number(const std::string& key, double def, double lo, double hi, bool open_lo) {
  used_.insert(key);
  if (!has(key)) return def;
  const nlohmann::json& v = at(key);
  if (!v.is_number()) fail(key, "must be a number");
  const double x = v.get<double>();
  const bool ok_lo = open_lo ? x > lo : x >= lo;
  if (!std::isfinite(x) || !ok_lo || x > hi) {
    std::string range = (open_lo ? "> " : ">= ") + Num(lo);
    if (std::isfinite(hi)) range += " and <= " + Num(hi);
    fail(key, "must be a number " + range);
  }
  return x;
}

int JsonReader::integer(const std::string& key, int def, int lo, int hi) {
  used_.insert(key);
  if (!has(key)) return def;
  const nlohmann::json& v = at(key);
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
    fail(key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(v.get<long long>());
}

bool JsonReader::boolean(const std::string& key, bool def) {
  used_.insert(key);
  if (!has(key)) return def;
  const nlohmann::json& v = at(key);
  if (!v.is_boolean()) fail(key, "must be true or false");
  return v.get<bool>();
}

std::string JsonReader::text(const std::string& key, const std::string& def) {
  used_.insert(key);
  if (!has(key)) return def;
  const nlohmann::json& v = at(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}

std::string JsonReader::choice(const std::string& key, const std::string& def,
                               const std::vector<std::string>& allowed) {
  used_.insert(key);
  if (!has(key)) return def;
  const nlohmann::json& v = at(key);
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  if (!v.is_string()) fail(key, "must be one of: " + list);
  const std::string s = v.get<std::string>();
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) fail(key, "must be one of: " + list);
  return s;
}

std::vector<double> JsonReader::numbers(const std::string& key, double lo, double hi) {
  used_.insert(key);
  if (!has(key)) return {};
  const nlohmann::json& v = at(key);
  if (!v.is_array()) fail(key, "must be an array of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()) || v[i].get<double>() < lo ||
        v[i].get<double>() > hi) {
      std::string range = ">= " + Num(lo) + (std::isfinite(hi) ? " and <= " + Num(hi) : "");
      throw InputError(file_ + ": " + key_path(key) + "[" + std::to_string(i) + "] = " + Shown(v[i]) +
                       ": must be a number " + range);
    }
    out.push_back(v[i].get<double>());
  }
  return out;
}

std::optional<JsonReader> JsonReader::object(const std::string& key) {
  used_.insert(key);
  if (!has(key)) return std::nullopt;
  const nlohmann::json& v = at(key);
  if (!v.is_object()) fail(key, "must be a JSON object");
  return JsonReader(v, key_path(key), file_);
}

std::vector<JsonReader> JsonReader::objects(const std::string& key) {
  used_.insert(key);
  std::vector<JsonReader> out;
  if (!has(key)) return out;
  const nlohmann::json& v = at(key);
  if (!v.is_array()) fail(key, "must be an array of objects");
  for (size_t i = 0; i < v.size(); ++i)
    out.emplace_back(v[i], key_path(key) + "[" + std::to_string(i) + "]", file_);
  return out;
}

void JsonReader::finish() const {
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    if (used_.count(it.key())) continue;
    std::string msg = file_ + ": unknown key '" + key_path(Clip(it.key())) + "'";
    // Suggest the nearest key this object knows (every key it asked for, present or not).
    std::string best;
    int best_d = 1 << 30;
    for (const std::string& k : used_) {
      // The length difference bounds the distance from below: no O(|a| |b|) work on a huge key.
      if (static_cast<int>(std::max(k.size(), it.key().size()) - std::min(k.size(), it.key().size())) >=
          best_d)
        continue;
      const int d = EditDistance(it.key(), k);
      if (d < best_d) best_d = d, best = k;
    }
    if (!best.empty() && best_d <= std::max<int>(2, static_cast<int>(best.size()) / 3))
      msg += " (did you mean '" + key_path(best) + "'?)";
    else if (!used_.empty()) {
      std::string list;
      for (const std::string& k : used_) list += (list.empty() ? "" : ", ") + k;
      msg += " (known keys here: " + list + ")";
    }
    throw InputError(msg);
  }
}

}  // namespace snakesim

namespace snakesim {

void CheckDuplicateKeys(const std::string& text, const std::string& file) {
  struct Frame {
    bool object = false;
    bool expect_key = false;
    std::string part;                   // its key in the parent object, or index in the parent array
    std::string last_key;               // the key whose value comes next
    long index = 0;                     // of an array: the entry being read
    std::map<std::string, long> lines;  // key → line of its first occurrence
  };
  std::vector<Frame> stack;
  long line = 1;
  const size_t n = text.size();
  for (size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '/') {  // comments (LoadScenarioJson allows them)
      while (i < n && text[i] != '\n') ++i;
      --i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      for (i += 2; i + 1 < n && !(text[i] == '*' && text[i + 1] == '/'); ++i)
        if (text[i] == '\n') ++line;
      ++i;
    } else if (c == '"') {
      const long at = line;
      std::string s;
      for (++i; i < n && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < n) s += text[i++];
        s += text[i];
      }
      if (!stack.empty() && stack.back().object && stack.back().expect_key) {
        Frame& f = stack.back();
        f.expect_key = false;
        f.last_key = s;
        const auto [it, fresh] = f.lines.emplace(s, at);
        if (!fresh) {
          // The key path only now (a path kept per level would be quadratic in a million nested arrays).
          std::string key;
          for (size_t k = 1; k < stack.size(); ++k) key += stack[k].part + ".";
          key += s;
          throw InputError(file + ": duplicate key '" + key + "' at lines " + std::to_string(it->second) +
                           " and " + std::to_string(at));
        }
      }
    } else if (c == '{' || c == '[') {
      Frame f;
      f.object = c == '{';
      f.expect_key = f.object;
      if (!stack.empty())
        f.part = stack.back().object ? stack.back().last_key : std::to_string(stack.back().index);
      stack.push_back(std::move(f));
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == ',') {
      if (!stack.empty()) {
        stack.back().expect_key = stack.back().object;
        ++stack.back().index;
      }
    }
  }
}

}  // namespace snakesim
