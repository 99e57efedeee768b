#pragma once
// One table per scenario enum: value ↔ the name the scenario file, the CLI and the UI spell ↔ a one-line
// description. The parser (io/scenario_file.cpp), the writer (io/scenario_json.cpp), ToString and the UI's
// choices all read the same table, so a new value or a new spelling is one line in one place.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snakesim {

template <typename E>
struct EnumName {
  E value;
  const char* name;         // as written in scenario files, on the command line and in scripts
  const char* description;  // one line, for help texts and tooltips
};

template <typename E>
using EnumTable = std::vector<EnumName<E>>;

// The name of v (the table's first entry if v is not in it, which a complete table never does).
template <typename E>
const char* NameOf(const EnumTable<E>& table, E v) {
  for (const EnumName<E>& e : table)
    if (e.value == v) return e.name;
  return table.front().name;
}

template <typename E>
const char* DescriptionOf(const EnumTable<E>& table, E v) {
  for (const EnumName<E>& e : table)
    if (e.value == v) return e.description;
  return table.front().description;
}

template <typename E>
std::optional<E> ValueOf(const EnumTable<E>& table, std::string_view name) {
  for (const EnumName<E>& e : table)
    if (name == e.name) return e.value;
  return std::nullopt;
}

template <typename E>
std::vector<std::string> NamesOf(const EnumTable<E>& table) {
  std::vector<std::string> out;
  out.reserve(table.size());
  for (const EnumName<E>& e : table) out.emplace_back(e.name);
  return out;
}

// "a, b or c", for messages.
template <typename E>
std::string NameList(const EnumTable<E>& table) {
  std::string s;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i > 0) s += i + 1 == table.size() ? " or " : ", ";
    s += table[i].name;
  }
  return s;
}

}  // namespace snakesim
