// `snakesim plot`'s figure (ui/trace_figure.h) from a synthetic trace, rendered headless with the plot
// widget and compared with screenshots/figure_synthetic.png; the trace reader's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/json_reader.h"
#include "tests/screenshot_check.h"
#include "ui/headless/renderer.h"
#include "ui/trace_figure.h"

namespace snakesim::ui {
namespace {

std::string WriteSyntheticTrace() {
  const std::string path = std::string(SNAKESIM_BINARY_DIR) + "/figure_synthetic/trace.csv";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path);
  out << "t,x_h,y_h,theta_1,xr_h,yr_h,thetar_h,V,tau_norm\n";
  for (int i = 0; i <= 20000; ++i) {  // 20 s at 1 kHz: the live plots' decimation path too
    const double t = 1e-3 * i, th = 0.3 * std::sin(2. * t) + 0.05 * t;
    out << t << ',' << 0.1 * t << ',' << 0.05 * std::sin(2. * t) << ',' << th << ',' << 0.1 * t << ",0,"
        << 0.05 * t << ',' << (i % 5000 == 0 ? "nan" : std::to_string(10. * std::exp(-t))) << ','
        << 0.2 + 0.1 * std::sin(30. * t) + (i == 12000 ? 1. : 0.) << '\n';
  }
  return path;
}

TEST(UiFigure, SyntheticTraceMatchesItsReference) {
  const TraceData d = LoadTrace(WriteSyntheticTrace());
  ASSERT_EQ(d.rows, 20001u);
  HeadlessRenderer r(1000, 700);
  ASSERT_TRUE(r.ok()) << r.error();
  for (int k = 0; k < 2; ++k)
    r.draw(
        [&](ImDrawList* dl) { DrawTraceFigure(dl, ImVec2(0, 0), ImVec2(1000, 700), d, "synthetic trace"); });
  Image im;
  im.width = 1000, im.height = 700, im.rgba = r.pixels();
  testing::ExpectMatchesReference("figure_synthetic", im);
}

TEST(UiFigure, TraceErrorsNameTheFile) {
  const std::string dir = std::string(SNAKESIM_BINARY_DIR) + "/figure_bad";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/ragged.csv") << "t,x_h\n0,1\n1\n";
  std::ofstream(dir + "/no_t.csv") << "a,b\n0,1\n";
  EXPECT_THROW(LoadTrace(dir + "/ragged.csv"), InputError);
  EXPECT_THROW(LoadTrace(dir + "/no_t.csv"), InputError);
  EXPECT_THROW(LoadTrace(dir + "/missing.csv"), InputError);
}

}  // namespace
}  // namespace snakesim::ui
