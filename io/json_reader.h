#pragma once
// Strict reading of a JSON object: every key is checked for type and range, every key not read is an error,
// and every message names the file, the key path, the value and what is allowed, e.g.
//   assets/scenarios/x.json: robot.n = 1: must be an integer >= 2
//   assets/scenarios/x.json: unknown key 'robot.mas' (did you mean 'robot.mass'?)
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/input_error.h"

namespace snakesim {

// Throws InputError naming the file, the key path and both line numbers if an object of this JSON text (valid
// JSON, comments allowed) has the same key twice: nlohmann::json keeps the last silently.
//   x.json: duplicate key 'robot.n' at lines 3 and 7
void CheckDuplicateKeys(const std::string& text, const std::string& file);

// Levenshtein distance, for "did you mean".
int EditDistance(const std::string& a, const std::string& b);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string path, std::string file);

  bool has(const std::string& key) const { return j_.contains(key); }
  bool was_read(const std::string& key) const { return used_.count(key) > 0; }
  // Numbers within [lo, hi] (inclusive unless the open_* flag is set).
  double number(const std::string& key, double def, double lo, double hi, bool open_lo = false);
  int integer(const std::string& key, int def, int lo, int hi);
  bool boolean(const std::string& key, bool def);
  std::string text(const std::string& key, const std::string& def);
  std::string choice(const std::string& key, const std::string& def, const std::vector<std::string>& allowed);
  std::vector<double> numbers(const std::string& key, double lo, double hi);
  std::optional<JsonReader> object(const std::string& key);
  std::vector<JsonReader> objects(const std::string& key);  // an array of objects
  // Throws for any key that was not read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& at(const std::string& key);
  const nlohmann::json& j_;
  std::string path_, file_;
  std::set<std::string> used_;
};

}  // namespace snakesim
