#pragma once
// Helpers of the atlas and shard CLI tests: CSV columns by name, masking the wall times.
#include <sstream>
#include <string>
#include <vector>

namespace snakesim::test {

// The fields of one CSV line (a quoted field may hold commas and "" for a quote).
inline std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cur += "\"\"", ++i;
      else if (c == '"')
        quoted = false, cur += c;
      else
        cur += c;
    } else if (c == '"') {
      quoted = true, cur += c;
    } else if (c == ',') {
      out.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

inline std::vector<std::vector<std::string>> CsvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(CsvFields(line));
  return rows;
}

// The CSV text with every field of column `name` replaced by "*".
inline std::string MaskCsvColumn(const std::string& text, const std::string& name) {
  const std::vector<std::vector<std::string>> rows = CsvRows(text);
  if (rows.empty()) return text;
  int col = -1;
  for (size_t i = 0; i < rows[0].size(); ++i)
    if (rows[0][i] == name) col = static_cast<int>(i);
  std::string out;
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t i = 0; i < rows[r].size(); ++i)
      out += (i ? "," : "") + (r > 0 && static_cast<int>(i) == col ? std::string("*") : rows[r][i]);
    out += "\n";
  }
  return out;
}

}  // namespace snakesim::test
