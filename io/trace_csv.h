#pragma once
// trace.csv, written and read here: a header, then one row per control step (README "Trace columns").
// Columns, in order:
//   t, x_h, y_h, theta_1, phi_1..phi_{n-1}, dx_h, dy_h, dtheta_1, dphi_1..dphi_{n-1}, tau_1..tau_{n-1},
//   xr_h, yr_h, thetar_h, V, tau_norm, failed_1..failed_{n-1},
//   xhat_h, yhat_h, thetahat_1, phihat_1..phihat_{n-1}, dxhat_h, dyhat_h, dthetahat_1,
//   dphihat_1..dphihat_{n-1}, tau_cmd_1..tau_cmd_{n-1}, contact_force_1..contact_force_n,
//   y_phi_1..y_phi_{n-1}
// failed_i is the joint's fault code: 0 healthy, 1 free (the paper's), 2 locked, 3 weak, 4 intermittent,
// 5 sensor_frozen, 6 sensor_bias (FaultCode, sim/simulation.h); y_phi_i the angle its sensor reported to the
// estimator (nan where the angle is lost).
// tau is the torque actually applied to the plant during the control step that starts at t. Values are
// printed as the shortest decimal that reads back to the same double (full precision).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace snakesim {

std::vector<std::string> TraceColumns(int n);
std::string TraceHeader(int n);
std::string TraceLine(const TraceRow& row);
// One row as numbers in the order of TraceColumns(n) (failed_i as its code): TraceWidth(n) = 9n + 10 values.
// TraceLine(TraceValues(row)) is TraceLine(row), byte for byte; the Session spools these numbers and formats
// them when it exports, and the Python module returns them as arrays.
int TraceWidth(int n);
void TraceValues(const TraceRow& row, double* out);
std::string TraceLine(const double* values, int width);

// The diagnosis columns written after those when the scenario's detector is not the oracle (issue 23):
// diagnosis_state (0 nominal, 1 suspect, 2 a fault declared: sim/diagnosis.h) and, with `residual`, one
// probability per hypothesis (HypothesisColumns: p_healthy, p_free_1 … p_free_{n−1}, p_locked_1 …
// p_locked_{n−1}). Empty with the oracle, so that every trace before them is unchanged.
std::vector<std::string> DiagnosisTraceColumns(const Scenario& s);
// The row's values of those columns, into out (DiagnosisTraceColumns(s).size() of them).
void DiagnosisTraceValues(const TraceRow& row, std::size_t count, double* out);

// A trace read back (`snakesim plot`, the reproduction report's figures): every column by name.
struct TraceData {
  std::string source;
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> values;  // column → one value per row ("nan" is NaN)
  std::size_t rows = 0;
  const std::vector<double>* column(const std::string& name) const;
};

// Throws InputError naming the file for a missing file, a ragged row or a missing t column. A path ending in
// .h5 or .hdf5 is read as trace.h5 (io/trace_h5.h).
TraceData LoadTrace(const std::string& path);

}  // namespace snakesim
