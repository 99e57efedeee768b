// trace.h5 (io/trace_h5.h) and the trace writers (io/trace_writer.h): the same numbers as trace.csv, to the
// bit; every k-th step; complete or absent; bad files named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "batch/run.h"
#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "io/trace_h5.h"
#include "io/trace_writer.h"
#include "session/requests.h"
#include "session/session.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::TempDir;

Scenario Sine(double duration) {
  Scenario s = LoadScenario(ResolveScenarioPath("case1_sine_truth"));
  s.duration = duration;
  return s;
}

void ExpectSameTrace(const TraceData& a, const TraceData& b) {
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.rows, b.rows);
  for (const std::string& c : a.columns) {
    const std::vector<double>& x = *a.column(c);
    const std::vector<double>& y = *b.column(c);
    ASSERT_EQ(x.size(), y.size()) << c;
    for (size_t k = 0; k < x.size(); ++k) {
      if (std::isnan(x[k])) {
        EXPECT_TRUE(std::isnan(y[k])) << c << " row " << k;
      } else {
        ASSERT_EQ(x[k], y[k]) << c << " row " << k;  // bit for bit: csv prints round-trip decimals
      }
    }
  }
}

TEST(TraceH5, RunWritesTheSameNumbersAsTheCsv) {
  const Scenario s = Sine(0.7);
  RunOptions csv, h5;
  csv.out_dir = TempDir("h5_csv");
  h5.out_dir = TempDir("h5_h5");
  h5.trace_format = TraceFormat::kH5;
  h5.scenario_json = R"({"name": "x"})";
  const RunResult rc = RunScenario(s, csv), rh = RunScenario(s, h5);
  EXPECT_EQ(std::filesystem::path(rh.trace_path).filename(), "trace.h5");
  EXPECT_EQ(rc.metrics.get("max_err_theta"), rh.metrics.get("max_err_theta"));
  const TraceData a = LoadTrace(rc.trace_path), b = LoadTrace(rh.trace_path);
  EXPECT_EQ(a.rows, 700u);
  EXPECT_EQ(b.columns, TraceColumns(s.robot.n));
  ExpectSameTrace(a, b);
  // Nothing left behind but the two files.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(h5.out_dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2);
}

TEST(TraceH5, EveryKthStepAndNoTrace) {
  const Scenario s = Sine(0.5);
  for (TraceFormat f : {TraceFormat::kCsv, TraceFormat::kH5}) {
    RunOptions o;
    o.out_dir = TempDir(std::string("every_") + ToString(f));
    o.trace_format = f;
    o.trace_every = 7;
    const RunResult r = RunScenario(s, o);
    const TraceData t = LoadTrace(r.trace_path);
    ASSERT_EQ(t.rows, 72u) << ToString(f);  // steps 0, 7, …, 497 of 500
    EXPECT_DOUBLE_EQ((*t.column("t"))[1], 7 * s.control_dt());
    EXPECT_DOUBLE_EQ(t.column("t")->back(), 497 * s.control_dt());
  }
  RunOptions none;
  none.out_dir = TempDir("trace_none");
  none.write_trace = false;
  const RunResult r = RunScenario(s, none);
  EXPECT_TRUE(r.trace_path.empty());
  EXPECT_TRUE(std::filesystem::exists(r.metrics_path));
  EXPECT_FALSE(std::filesystem::exists(none.out_dir + "/trace.csv"));
  EXPECT_FALSE(std::filesystem::exists(none.out_dir + "/trace.h5"));
}

TEST(TraceH5, WriterRoundTripsNanAndIsAbsentUntilCommitted) {
  const std::string dir = TempDir("h5_writer");
  std::filesystem::create_directories(dir);
  const int n = 3, w = TraceWidth(n);
  TraceMeta meta;
  meta.n = n;
  meta.scenario_json = "{}";
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < 10000; ++k) {  // more than one chunk (4096 rows)
    std::vector<double> v(w);
    for (int i = 0; i < w; ++i) v[i] = k * 1e-3 + i * 0.1 + 1e-17 * k;
    if (k == 5) v[4] = NAN, v[5] = -0.0, v[6] = 1e300;
    rows.push_back(v);
  }
  {
    auto writer = OpenTraceWriter(TraceFormat::kH5, dir, meta);
    for (const auto& v : rows) writer->row(v.data());
    EXPECT_FALSE(std::filesystem::exists(dir + "/trace.h5"));  // only the temporary file so far
    // destroyed without commit: the temporary file goes too
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  auto writer = OpenTraceWriter(TraceFormat::kH5, dir, meta);
  for (const auto& v : rows) writer->row(v.data());
  writer->commit();
  const TraceData t = LoadTrace(dir + "/trace.h5");
  ASSERT_EQ(t.rows, rows.size());
  ASSERT_EQ(t.columns, TraceColumns(n));
  for (size_t k = 0; k < rows.size(); ++k)
    for (int i = 0; i < w; ++i) {
      const double got = (*t.column(t.columns[i]))[k];
      if (std::isnan(rows[k][i]))
        ASSERT_TRUE(std::isnan(got));
      else
        ASSERT_EQ(got, rows[k][i]) << t.columns[i] << " row " << k;
    }
  EXPECT_TRUE(std::signbit((*t.column(t.columns[5]))[5]));
}

TEST(TraceH5, SessionExportsH5EveryKthStepOrNoTrace) {
  Session s(test::Default(), {}, SessionOptions::EveryStep());  // a row per control step, as scripts record
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(s.step());
  const std::string csv = TempDir("export_csv"), h5 = TempDir("export_h5"), none = TempDir("export_none");
  std::string tp, mp;
  ASSERT_EQ(s.export_to(csv, &tp, &mp), "");
  RequestQueue q;
  TraceExportOptions o;
  o.format = TraceFormat::kH5;
  o.trace_every = 5;
  q.post(ExportSession{h5, /*timestamped=*/false, "session", o});
  const std::vector<std::string> msg = ApplyRequests(s, q);
  ASSERT_EQ(msg.size(), 1u);
  EXPECT_NE(msg[0].find(h5 + "/trace.h5"), std::string::npos) << msg[0];
  const TraceData a = LoadTrace(tp), b = LoadTrace(h5 + "/trace.h5");
  ASSERT_EQ(a.rows, 50u);
  ASSERT_EQ(b.rows, 10u);
  ASSERT_EQ(a.columns, b.columns);
  for (const std::string& c : a.columns)
    for (size_t k = 0; k < b.rows; ++k)
      if (!std::isnan((*a.column(c))[5 * k])) {
        ASSERT_EQ((*b.column(c))[k], (*a.column(c))[5 * k]) << c << k;
      }
  o.write_trace = false;
  q.post(ExportSession{none, /*timestamped=*/false, "session", o});
  EXPECT_NE(ApplyRequests(s, q)[0].find("no trace"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(none + "/metrics.json"));
  EXPECT_FALSE(std::filesystem::exists(none + "/trace.h5"));
  EXPECT_FALSE(std::filesystem::exists(none + "/trace.csv"));
}

TEST(TraceH5, UnitsOfTheColumns) {
  EXPECT_EQ(TraceUnit("t"), "s");
  EXPECT_EQ(TraceUnit("x_h"), "m");
  EXPECT_EQ(TraceUnit("yhat_h"), "m");
  EXPECT_EQ(TraceUnit("theta_1"), "rad");
  EXPECT_EQ(TraceUnit("phihat_3"), "rad");
  EXPECT_EQ(TraceUnit("thetar_h"), "rad");
  EXPECT_EQ(TraceUnit("dx_h"), "m/s");
  EXPECT_EQ(TraceUnit("dphi_2"), "rad/s");
  EXPECT_EQ(TraceUnit("dthetahat_1"), "rad/s");
  EXPECT_EQ(TraceUnit("tau_4"), "N m");
  EXPECT_EQ(TraceUnit("tau_cmd_4"), "N m");
  EXPECT_EQ(TraceUnit("tau_norm"), "N m");
  EXPECT_EQ(TraceUnit("failed_2"), "1");
}

TEST(TraceH5, BadFilesAreNamed) {
  const std::string dir = TempDir("h5_bad");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/not.h5") << "t,x\n1,2\n";
  try {
    LoadTrace(dir + "/not.h5");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not.h5: not an HDF5 file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadTrace(dir + "/missing.h5"), InputError);
  EXPECT_THROW(ParseTraceFormat("parquet", "--trace-format"), InputError);
  // A directory that cannot be written is refused by name.
  TraceMeta meta;
  meta.n = 2;
  EXPECT_THROW(OpenTraceWriter(TraceFormat::kH5, dir + "/no/such/dir", meta), InputError);
}

}  // namespace
}  // namespace snakesim
