#include "io/trace_csv.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/json_reader.h"
#include "io/trace_h5.h"

namespace snakesim {

std::vector<std::string> TraceColumns(int n) {
  std::vector<std::string> c = {"t", "x_h", "y_h", "theta_1"};
  for (int i = 1; i < n; ++i) c.push_back(fmt::format("phi_{}", i));
  for (const char* s : {"dx_h", "dy_h", "dtheta_1"}) c.push_back(s);
  for (int i = 1; i < n; ++i) c.push_back(fmt::format("dphi_{}", i));
  for (int i = 1; i < n; ++i) c.push_back(fmt::format("tau_{}", i));
  for (const char* s : {"xr_h", "yr_h", "thetar_h", "V", "tau_norm"}) c.push_back(s);
  for (int i = 1; i < n; ++i) c.push_back(fmt::format("failed_{}", i));
  // The estimate the controller used (= the truth with the truth estimator), appended so that the columns
  // above keep their positions.
  for (const char* s : {"xhat_h", "yhat_h", "thetahat_1"}) c.push_back(s);
  for (int i = 1; i < n; ++i) c.push_back(fmt::format("phihat_{}", i));
  for (const char* s : {"dxhat_h", "dyhat_h", "dthetahat_1"}) c.push_back(s);
  for (int i = 1; i < n; ++i) c.push_back(fmt::format("dphihat_{}", i));
  // The torque the controller commanded (eq. 7, after the torque limit, 0 on a failed joint), before the
  // torque noise and, with servo actuation, before the motors (paper Fig. 14 compares it with tau_i).
  for (int i = 1; i < n; ++i) c.push_back(fmt::format("tau_cmd_{}", i));
  // The norm of the contact force on each link (obstacles and other links, sim/world.h; 0 on the model
  // plant).
  for (int i = 1; i <= n; ++i) c.push_back(fmt::format("contact_force_{}", i));
  // The joint angles as the sensors measured them (noise and sensor faults, sim/failures.h): what the
  // estimator got; empty (NaN) where the angle is lost (a free joint).
  for (int i = 1; i < n; ++i) c.push_back(fmt::format("y_phi_{}", i));
  return c;
}

std::string TraceHeader(int n) {
  std::string s;
  for (const std::string& c : TraceColumns(n)) s += (s.empty() ? "" : ",") + c;
  return s + "\n";
}

int TraceWidth(int n) { return 1 + 4 * (n + 2) + 4 * (n - 1) + 5 + n; }

void TraceValues(const TraceRow& r, double* out) {
  *out++ = r.t;
  for (Eigen::Index i = 0; i < r.x.q.size(); ++i) *out++ = r.x.q(i);
  for (Eigen::Index i = 0; i < r.x.qd.size(); ++i) *out++ = r.x.qd(i);
  for (Eigen::Index i = 0; i < r.tau.size(); ++i) *out++ = r.tau(i);
  for (int i = 0; i < 3; ++i) *out++ = r.ref.w(i);
  *out++ = r.V;
  *out++ = r.tau_norm;
  // failed_i: the fault code (0 healthy, 1 free, 2 locked, …: FaultCode, sim/simulation.h).
  for (size_t i = 0; i < r.failed.size(); ++i)
    *out++ = i < r.fault.size() ? static_cast<double>(r.fault[i]) : r.failed[i] ? 1. : 0.;
  for (Eigen::Index i = 0; i < r.x.q.size(); ++i) *out++ = i < r.estimate.q.size() ? r.estimate.q(i) : NAN;
  for (Eigen::Index i = 0; i < r.x.qd.size(); ++i) *out++ = i < r.estimate.qd.size() ? r.estimate.qd(i) : NAN;
  for (Eigen::Index i = 0; i < r.tau.size(); ++i) *out++ = i < r.tau_cmd.size() ? r.tau_cmd(i) : NAN;
  const Eigen::Index n = r.x.q.size() - 2;
  for (Eigen::Index i = 0; i < n; ++i) *out++ = i < r.contact_force.size() ? r.contact_force(i) : 0.;
  for (Eigen::Index i = 0; i < n - 1; ++i) *out++ = i < r.y_phi.size() ? r.y_phi(i) : NAN;
}

std::string TraceLine(const double* v, int width) {
  // "{}" prints the shortest decimal that reads back to the same double (1 and 0 for the failed flags).
  fmt::memory_buffer b;
  for (int i = 0; i < width; ++i) fmt::format_to(std::back_inserter(b), i ? ",{}" : "{}", v[i]);
  b.push_back('\n');
  return fmt::to_string(b);
}

std::string TraceLine(const TraceRow& r) {
  const int width = TraceWidth(static_cast<int>(r.x.q.size()) - 2);
  std::vector<double> v(width);
  TraceValues(r, v.data());
  return TraceLine(v.data(), width);
}

const std::vector<double>* TraceData::column(const std::string& name) const {
  const auto it = values.find(name);
  return it == values.end() ? nullptr : &it->second;
}

TraceData LoadTrace(const std::string& path) {
  const auto ends_with = [&path](const std::string& e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends_with(".h5") || ends_with(".hdf5")) return LoadTraceH5(path);
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the trace");
  TraceData d;
  d.source = path;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty trace");
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) d.columns.push_back(c);
  std::vector<std::vector<double>*> cols;
  for (const std::string& c : d.columns) cols.push_back(&d.values[c]);
  for (long row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    std::size_t k = 0;
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p || k >= cols.size())
        throw InputError(path + ":" + std::to_string(row) + ": expected " + std::to_string(cols.size()) +
                         " numbers");
      cols[k++]->push_back(v);
      p = *end == ',' ? end + 1 : end;
    }
    if (k != cols.size())
      throw InputError(path + ":" + std::to_string(row) + ": " + std::to_string(k) + " values, expected " +
                       std::to_string(cols.size()));
    ++d.rows;
  }
  if (!d.column("t")) throw InputError(path + ": no 't' column (is it a snakesim trace.csv?)");
  return d;
}

}  // namespace snakesim
