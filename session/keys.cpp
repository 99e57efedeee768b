#include "session/keys.h"

#include <cctype>

namespace snakesim::key {

int FromName(const std::string& name) {
  if (name.size() == 1) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
    if (c >= 'a' && c <= 'z') return kA + (c - 'a');
    if (c >= '0' && c <= '9') return k0 + (c - '0');
    if (c == '.') return kPeriod;
    if (c == '[') return kLeftBracket;
    if (c == ']') return kRightBracket;
  }
  struct Named {
    const char* name;
    int code;
  };
  static constexpr Named kNamed[] = {
      {"space", kSpace}, {"period", kPeriod}, {"up", kUp},         {"down", kDown},          {"left", kLeft},
      {"right", kRight}, {"home", kHome},     {"tab", kTab},       {"escape", kEscape},      {"esc", kEscape},
      {"f1", kF1},       {"f12", kF12},       {"delete", kDelete}, {"backspace", kBackspace}};
  for (const Named& n : kNamed)
    if (name == n.name) return n.code;
  return -1;
}

}  // namespace snakesim::key
