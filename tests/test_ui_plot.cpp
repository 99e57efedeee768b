// The plot widget's axis ticks (ui/plot.h).
#include <gtest/gtest.h>

#include <vector>

#include "ui/plot.h"

namespace snakesim::ui {
namespace {

TEST(UiPlot, NiceTicks) {
  const std::vector<double> t = NiceTicks(-0.37, 1.2, 6);
  ASSERT_FALSE(t.empty());
  const double step = t[1] - t[0];
  EXPECT_NEAR(step, 0.5, 1e-12);
  EXPECT_NEAR(t.front(), 0., 1e-12);
  EXPECT_NEAR(t.back(), 1.0, 1e-12);
  EXPECT_TRUE(NiceTicks(1., 1., 5).empty());
  EXPECT_EQ(NiceTicks(0., 100., 5).size(), 6u);  // 0, 20, …, 100
}

}  // namespace
}  // namespace snakesim::ui
