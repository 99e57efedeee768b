#include "batch/report_template.h"

#include <fmt/format.h>

#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "io/input_error.h"

namespace snakesim {

namespace {

bool IsKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool IsKey(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!IsKeyChar(c)) return false;
  return true;
}

bool IsBlank(const std::string& line) { return line.find_first_not_of(" \t") == std::string::npos; }

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t at = 0;
  while (true) {
    const size_t nl = text.find('\n', at);
    lines.push_back(text.substr(at, nl == std::string::npos ? std::string::npos : nl - at));
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (size_t k = 0; k < lines.size(); ++k) out += (k ? "\n" : "") + lines[k];
  return out;
}

// The key of a line that holds only "{{key}}".
std::optional<std::string> BlockKey(const std::string& line) {
  if (line.size() < 5 || line.compare(0, 2, "{{") != 0 || line.compare(line.size() - 2, 2, "}}") != 0)
    return std::nullopt;
  std::string key = line.substr(2, line.size() - 4);
  if (!IsKey(key)) return std::nullopt;
  return key;
}

// The keys of the placeholders in line; throws (via fail) on an unclosed or malformed one.
template <typename Fail>
std::vector<std::string> Placeholders(const std::string& line, Fail&& fail) {
  std::vector<std::string> keys;
  for (size_t at = line.find("{{"); at != std::string::npos; at = line.find("{{", at)) {
    const size_t end = line.find("}}", at + 2);
    if (end == std::string::npos) fail("unclosed \"{{\" (a placeholder is {{key}})");
    const std::string key = line.substr(at + 2, end - at - 2);
    if (!IsKey(key)) fail("malformed placeholder \"{{" + key + "}}\" (a key is letters, digits and '_')");
    keys.push_back(key);
    at = end + 2;
  }
  return keys;
}

std::string Listed(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// Drops the blank lines at both ends.
std::vector<std::string> Trimmed(std::vector<std::string> lines) {
  while (!lines.empty() && IsBlank(lines.back())) lines.pop_back();
  size_t first = 0;
  while (first < lines.size() && IsBlank(lines[first])) ++first;
  lines.erase(lines.begin(), lines.begin() + static_cast<long>(first));
  return lines;
}

}  // namespace

TemplateValues& TemplateValues::text(const std::string& key, const std::string& text) {
  lines[key] = SplitLines(text);
  return *this;
}

TemplateValues& TemplateValues::rows(const std::string& key, const std::vector<std::string>& rows) {
  lines[key] = rows;
  return *this;
}

ReportTemplate ReportTemplate::Load(const std::string& path, const TemplateSpec& spec) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the report template");
  std::stringstream ss;
  ss << in.rdbuf();
  return Parse(ss.str(), path, spec);
}

ReportTemplate ReportTemplate::Parse(const std::string& text, const std::string& path,
                                     const TemplateSpec& spec) {
  static const std::regex marker(R"(^<!--\s*(section|note):\s*([A-Za-z0-9_]+)\s*-->\s*$)");
  static const std::regex marker_like(R"(^<!--\s*(section|note)\b.*)");
  ReportTemplate t;
  t.path_ = path;
  std::vector<std::string>* current = nullptr;
  std::string where;  // "section 'NAME'" or "note 'NAME'"
  const std::set<std::string>* allowed = nullptr;
  std::vector<std::string> lines = SplitLines(text);
  if (!lines.empty() && lines.back().empty()) lines.pop_back();  // the file's final newline
  for (size_t k = 0; k < lines.size(); ++k) {
    std::string line = lines[k];
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto fail = [&](const std::string& what) {
      throw InputError(fmt::format("{}:{}: {}{}", path, k + 1, where.empty() ? "" : where + ": ", what));
    };
    std::smatch m;
    if (std::regex_match(line, m, marker)) {
      const bool note = m[1] == "note";
      const std::string name = m[2];
      where.clear();
      if (note) {
        if (t.notes_.count(name)) fail("note '" + name + "' appears twice");
        current = &t.notes_[name];
        allowed = nullptr;
        where = "note '" + name + "'";
      } else {
        const auto it = spec.find(name);
        if (it == spec.end()) {
          std::set<std::string> known;
          for (const auto& [s, keys] : spec) known.insert(s);
          fail("unknown section '" + name + "' (known: " + Listed(known) + ")");
        }
        if (t.sections_.count(name)) fail("section '" + name + "' appears twice");
        current = &t.sections_[name];
        allowed = &it->second;
        where = "section '" + name + "'";
      }
      continue;
    }
    if (std::regex_match(line, marker_like))
      fail("malformed marker \"" + line +
           "\" (a marker line is <!-- section: NAME --> or <!-- note: NAME -->)");
    if (!current) continue;  // the documentation before the first marker
    for (const std::string& key : Placeholders(line, fail)) {
      if (!allowed) fail("a note holds no placeholders, found {{" + key + "}}");
      if (!allowed->count(key))
        fail("unknown placeholder {{" + key + "}} (known here: " + Listed(*allowed) + ")");
    }
    current->push_back(line);
  }
  for (const auto& [name, keys] : spec)
    if (!t.sections_.count(name)) throw InputError(path + ": missing section '" + name + "'");
  for (auto& [name, body] : t.sections_) body = Trimmed(body);
  for (auto& [name, body] : t.notes_) body = Trimmed(body);
  return t;
}

std::string ReportTemplate::Fill(const std::string& name, const TemplateValues& values) const {
  const auto it = sections_.find(name);
  if (it == sections_.end()) throw std::logic_error("ReportTemplate::Fill: no section '" + name + "'");
  const std::vector<std::string>& lines = it->second;
  std::vector<std::string> out;
  for (size_t k = 0; k < lines.size(); ++k) {
    if (const std::optional<std::string> key = BlockKey(lines[k])) {
      const auto v = values.lines.find(*key);
      if (v == values.lines.end()) {
        if (k + 1 < lines.size() && IsBlank(lines[k + 1])) ++k;  // left out: close up
      } else {
        out.insert(out.end(), v->second.begin(), v->second.end());
      }
      continue;
    }
    const std::string& line = lines[k];
    std::string filled;
    size_t at = 0;
    for (size_t open = line.find("{{"); open != std::string::npos; open = line.find("{{", at)) {
      const size_t close = line.find("}}", open + 2);  // present: Parse checked every line
      filled += line.substr(at, open - at);
      const auto v = values.lines.find(line.substr(open + 2, close - open - 2));
      if (v != values.lines.end()) filled += Join(v->second);
      at = close + 2;
    }
    out.push_back(filled + line.substr(at));
  }
  while (!out.empty() && IsBlank(out.back())) out.pop_back();
  return Join(out);
}

std::string ReportTemplate::Note(const std::string& name) const {
  const auto it = notes_.find(name);
  return it == notes_.end() ? "" : Join(it->second);
}

std::vector<std::string> ReportTemplate::NoteNames() const {
  std::vector<std::string> names;
  for (const auto& [name, body] : notes_) names.push_back(name);
  return names;
}

}  // namespace snakesim
