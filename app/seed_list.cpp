// Seed lists of the batch commands (app/commands.h ParseSeedList).
#include <string>
#include <vector>

#include "app/commands.h"
#include "io/input_error.h"

namespace snakesim::app {

std::vector<unsigned> ParseSeedList(const std::string& text, const std::string& option) {
  std::vector<unsigned> out;
  size_t p = 0;
  while (!text.empty() && p <= text.size()) {
    size_t q = text.find(',', p);
    if (q == std::string::npos) q = text.size();
    const std::string item = text.substr(p, q - p);
    const size_t dash = item.find('-', 1);
    try {
      size_t u1 = 0, u2 = 0;
      const long a = std::stol(item.substr(0, dash), &u1);
      const long b = dash == std::string::npos ? a : std::stol(item.substr(dash + 1), &u2);
      if (u1 != (dash == std::string::npos ? item.size() : dash) ||
          (dash != std::string::npos && u2 != item.size() - dash - 1) || a < 0 || b < a || b > 4294967295L ||
          b - a > 100000)
        throw std::invalid_argument("range");
      for (long s = a; s <= b; ++s) out.push_back(static_cast<unsigned>(s));
    } catch (const std::exception&) {
      throw InputError(option + " " + text + ": '" + item +
                       "' is not a seed or a range of seeds (e.g. 1-5,8)");
    }
    p = q + 1;
  }
  return out;
}

}  // namespace snakesim::app
