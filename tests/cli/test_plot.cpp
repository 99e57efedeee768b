// `snakesim plot`: PNG, SVG or PDF by --out's extension (cairo), an unknown extension refused before the
// trace is read, and the default title: the trace's scenario name, not its path.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/cli/cli_runner.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Cli;
using test::MakeCli;
using test::Slurp;

TEST(CliPlot, WritesPngSvgOrPdfByTheExtension) {
  const Cli cli = MakeCli("cli_plot");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  ASSERT_EQ(cli("run case1_sine_truth --duration 1 --out " + d + "/run"), 0) << cli.log();
  ASSERT_EQ(cli("run case1_sine_truth --duration 1 --trace-format h5 --out " + d + "/h5"), 0) << cli.log();
  const std::string trace = d + "/run/trace.csv";
  ASSERT_EQ(cli("plot " + trace + " --out " + d + "/f.svg"), 0) << cli.log();
  const std::string svg = Slurp(d + "/f.svg");
  EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0) << svg.substr(0, 60);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("PNG"), std::string::npos);  // not image data under an .svg name
  ASSERT_EQ(cli("plot " + trace + " --out " + d + "/f.pdf"), 0) << cli.log();
  EXPECT_EQ(Slurp(d + "/f.pdf").rfind("%PDF-", 0), 0u);
  ASSERT_EQ(cli("plot " + d + "/h5/trace.h5 --out " + d + "/f.PNG --size 800x600"), 0) << cli.log();
  EXPECT_EQ(Slurp(d + "/f.PNG").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(cli.log().find("800x600"), std::string::npos) << cli.log();

  // An unknown extension: exit 2, the path and the accepted ones named, nothing written.
  EXPECT_EQ(cli("plot " + trace + " --out " + d + "/f.jpg"), 2);
  EXPECT_NE(cli.log().find("snakesim: error: "), std::string::npos) << cli.log();
  EXPECT_NE(cli.log().find(d + "/f.jpg"), std::string::npos) << cli.log();
  EXPECT_NE(cli.log().find(".png, .svg or .pdf"), std::string::npos) << cli.log();
  EXPECT_FALSE(std::filesystem::exists(d + "/f.jpg"));
  EXPECT_EQ(cli("plot " + trace + " --out " + d + "/noext"), 2);

  // The default title is the scenario's name (from metrics.json beside trace.csv, or trace.h5's
  // attribute): the same picture as with --title NAME, another one than with no title.
  ASSERT_EQ(cli("plot " + trace + " --out " + d + "/default.png"), 0) << cli.log();
  ASSERT_EQ(cli("plot " + trace + " --title case1_sine_truth --out " + d + "/named.png"), 0) << cli.log();
  ASSERT_EQ(cli("plot " + trace + " --title '' --out " + d + "/none.png"), 0) << cli.log();
  ASSERT_EQ(cli("plot " + d + "/h5/trace.h5 --out " + d + "/h5.png"), 0) << cli.log();
  EXPECT_EQ(Slurp(d + "/default.png"), Slurp(d + "/named.png"));
  EXPECT_NE(Slurp(d + "/default.png"), Slurp(d + "/none.png"));
  EXPECT_EQ(Slurp(d + "/h5.png"), Slurp(d + "/named.png"));  // same run, same numbers, same title
}

}  // namespace
}  // namespace snakesim
