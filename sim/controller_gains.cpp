#include "sim/controller_gains.h"

#include <cmath>
#include <sstream>

namespace snakesim {

namespace {

// "K_w1[0] = -1: must be a finite number >= 0" for the first bad entry of v, or "".
std::string CheckEntries(const char* key, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(v(i) >= 0.) || !std::isfinite(v(i))) {
      std::ostringstream e;
      e << "controller.gains." << key << "[" << i << "] = " << v(i) << ": must be a finite number >= 0";
      return e.str();
    }
  return "";
}

std::string CheckRange(const char* key, double v, double hi) {
  if (v >= 0. && v <= hi) return "";
  std::ostringstream e;
  e << "controller.serpenoid." << key << " = " << v << ": must be a number from 0 to " << hi;
  return e.str();
}

}  // namespace

std::string CheckGains(const ControllerGains& g, int n) {
  if (std::string e = CheckEntries("K_w1", g.K_w1); !e.empty()) return e;
  if (std::string e = CheckEntries("K_w2", g.K_w2); !e.empty()) return e;
  if (g.K_phi.size() != 0 && g.K_phi.size() != n - 1) {
    std::ostringstream e;
    e << "controller.gains.K_phi has " << g.K_phi.size() << " entries: need n - 1 = " << n - 1;
    return e.str();
  }
  if (std::string e = CheckEntries("K_phi", g.K_phi); !e.empty()) return e;
  if (!(g.torque_limit > 0.)) {
    std::ostringstream e;
    e << "controller.gains.torque_limit = " << g.torque_limit << ": must be > 0 (infinite: no limit)";
    return e.str();
  }
  if (std::string e = CheckRange("alpha", g.serpenoid.alpha, kMaxSerpenoidAlpha); !e.empty()) return e;
  if (std::string e = CheckRange("v", g.serpenoid.v, kMaxSerpenoidRate); !e.empty()) return e;
  return CheckRange("T", g.serpenoid.T, kMaxSerpenoidRate);
}

}  // namespace snakesim
