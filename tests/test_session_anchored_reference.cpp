// A scripted reference restarted at a pose and time (session/anchored_reference.h): it starts at the anchor
// pose at the anchor time and moves as the inner reference does, turned by the change of heading.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "session/anchored_reference.h"
#include "sim/reference.h"

namespace snakesim {
namespace {

TEST(SessionAnchoredReference, AnchoredReferenceStartsAtTheAnchorPose) {
  auto inner = std::make_unique<StraightReference>(Eigen::Vector2d(3., 4.), 0., 0.1);
  AnchoredReference r(std::move(inner), Eigen::Vector3d(1., 2., M_PI / 2.), 5.);
  const RefSample a = r.sample(5.), b = r.sample(7.);
  EXPECT_LT((a.w - Eigen::Vector3d(1., 2., M_PI / 2.)).norm(), 1e-12);
  EXPECT_LT((b.w - Eigen::Vector3d(1., 2.2, M_PI / 2.)).norm(), 1e-12);
  EXPECT_LT((b.wd - Eigen::Vector3d(0., 0.1, 0.)).norm(), 1e-12);
}

}  // namespace
}  // namespace snakesim
