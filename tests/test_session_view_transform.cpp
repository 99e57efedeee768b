// The view transform (session/view_transform.h): screen ↔ world round trip with world y up, zoom about the
// cursor, pan in pixels.
#include <gtest/gtest.h>

#include "session/view_transform.h"

namespace snakesim {
namespace {

TEST(SessionViewTransform, ScreenWorldRoundTripAndZoomAboutCursor) {
  ViewTransform v;
  v.center = {0.3, -0.2};
  v.pixels_per_meter = 731.;
  const Eigen::Vector2d p(1.25, -0.5);
  EXPECT_LT((v.to_world(v.to_screen(p)) - p).norm(), 1e-12);
  EXPECT_GT(v.to_screen({0.3, 0.0}).y(), v.to_screen({0.3, 1.0}).y());  // world y up is screen y down
  const Eigen::Vector2d cursor(200., 650.);
  const Eigen::Vector2d under = v.to_world(cursor);
  v.zoom_about(cursor, 1.7);
  EXPECT_LT((v.to_world(cursor) - under).norm(), 1e-12);
  v.pan_pixels({10., 0.});
  EXPECT_NEAR(v.to_world(cursor + Eigen::Vector2d(10., 0.)).x(), under.x(), 1e-12);
}

}  // namespace
}  // namespace snakesim
