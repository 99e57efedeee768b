#pragma once
// Editing a scenario's JSON document before it is parsed: `sweep --param`, `table --set`, `reproduce`'s
// variants. The edited document goes through ParseScenario like any file, so every key gets the same checks.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace snakesim {

// Sets doc[path] = value, creating missing objects on the way. Throws InputError naming `file` and the path
// if a part of it is not an object (or, for a numeric part, an array index in range), or if the key already
// holds something other than a number.
void SetNumberAtPath(nlohmann::json& doc, const std::string& path, double value, const std::string& file);
// The same for any JSON value; an existing value must have the same JSON type (number, string, bool, …).
void SetValueAtPath(nlohmann::json& doc, const std::string& path, const nlohmann::json& value,
                    const std::string& file);
// "key.path=value" → (path, value): the value is read as JSON ("0.1", "true", "\"straight\"") or, failing
// that, as a string ("straight"). Throws InputError without '='.
std::pair<std::string, nlohmann::json> ParseAssignment(const std::string& text);

}  // namespace snakesim
