// Head references (paper eqs. 16, 17, 21, a circle, the operator's): ẇʳ against central differences of wʳ,
// the heading convention (π added to Section V angles), the right turn's jump, and MakeReference's defaults.
#include <gtest/gtest.h>

#include <memory>

#include "sim/angles.h"
#include "sim/factories.h"
#include "sim/operator_reference.h"
#include "sim/references.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

// ẇʳ(t) against (wʳ(t+h) − wʳ(t−h)) / 2h at several times (headings compared unwrapped).
void ExpectDerivativeConsistent(Reference& r, const std::vector<double>& times) {
  const double h = 1e-5;
  for (double t : times) {
    const RefSample s = r.sample(t);
    const Eigen::Vector3d fd = (r.sample(t + h).w - r.sample(t - h).w) / (2. * h);
    EXPECT_LT((s.wd - fd).norm(), 1e-8) << r.name() << " at t = " << t;
  }
}

TEST(References, DerivativesMatchCentralDifferences) {
  RightTurnReference rt(Eigen::Vector2d(1., 2.));
  ExpectDerivativeConsistent(rt, {0.5, 10., 49.9, 50.1, 80.});
  SineReference sine(Eigen::Vector2d(0., 0.), 0.07);
  ExpectDerivativeConsistent(sine, {0., 3., 17., 42., 101.});
  SineSec6Reference sec6(Eigen::Vector2d(0., 0.), 0.15, 1.2, 0.05);
  ExpectDerivativeConsistent(sec6, {0., 3., 17., 42., 101.});
  CircleReference left(Eigen::Vector2d(1., 0.), 0.3, 2., 0.1, +1),
      right(Eigen::Vector2d(1., 0.), 0.3, 2., 0.1, -1);
  ExpectDerivativeConsistent(left, {0., 5., 50.});
  ExpectDerivativeConsistent(right, {0., 5., 50.});
  StraightReference straight(Eigen::Vector2d(1., 1.), 2., 0.1);
  ExpectDerivativeConsistent(straight, {0., 5.});
}

TEST(References, RightTurnOfEq16WithHeadingPlusPi) {
  RightTurnReference rt(Eigen::Vector2d(0.5, -1.));
  const RefSample a = rt.sample(20.);
  EXPECT_TRUE(a.w.isApprox(Eigen::Vector3d(0.5 - 2., -1., M_PI)));  // paper: [−0.1 t, 0, 0]
  EXPECT_TRUE(a.wd.isApprox(Eigen::Vector3d(-0.1, 0., 0.)));
  // At the jump: the t ≥ 50 s branch and its one-sided derivative.
  const RefSample j = rt.sample(50.);
  EXPECT_TRUE(j.w.isApprox(Eigen::Vector3d(0.5 - 5., -1., M_PI / 2.)));  // paper: [−5, 0, −π/2]
  EXPECT_TRUE(j.wd.isApprox(Eigen::Vector3d(0., 0.1, 0.)));
  const RefSample before = rt.sample(std::nextafter(50., 0.));
  EXPECT_EQ(before.w(2), M_PI);
  EXPECT_NEAR(std::abs(WrapAngle(j.w(2) - before.w(2))), M_PI / 2., 1e-15);  // a π/2 right turn
  const RefSample b = rt.sample(70.);
  EXPECT_TRUE(b.w.isApprox(Eigen::Vector3d(0.5 - 5., 1., M_PI / 2.)));
}

TEST(References, SineOfEq17UsesThePrintedHeading) {
  SineReference sine(Eigen::Vector2d::Zero(), 0.05);
  const RefSample s0 = sine.sample(0.);
  EXPECT_NEAR(s0.w(0), 0., 1e-15);
  EXPECT_NEAR(s0.w(1), 0., 1e-15);
  EXPECT_NEAR(s0.w(2), M_PI + std::atan(-0.6), 1e-15);
  // θ_h(0) = α (paper sense) gives the paper's initial heading error of 1.06 rad.
  EXPECT_NEAR(std::abs(WrapAngle(M_PI + M_PI / 6. - s0.w(2))), 1.06, 5e-3);
  const RefSample s = sine.sample(10.);
  EXPECT_NEAR(s.w(0), -0.5, 1e-15);
  EXPECT_NEAR(s.w(1), 0.6 * std::sin(1.), 1e-15);
}

TEST(References, SectionSixSineIsUsedAsPrinted) {
  // v_x = 0.15, L = 2nl = 1.2 (n = 10, l = 0.06), b = v_x/3: the heading faces forward, no π.
  SineSec6Reference r(Eigen::Vector2d::Zero(), 0.15, 1.2, 0.05);
  const RefSample s = r.sample(4.);
  EXPECT_NEAR(s.w(0), 0.6, 1e-15);
  EXPECT_NEAR(s.w(1), -1.2 * std::sin(0.2), 1e-15);
  EXPECT_NEAR(s.w(2), std::atan(-0.4 * std::cos(0.2)), 1e-15);
  // Eq. 21's heading is the path tangent.
  EXPECT_NEAR(s.w(2), std::atan2(s.wd(1), s.wd(0)), 1e-12);
}

TEST(References, CircleStaysOnItsRadius) {
  const Eigen::Vector2d p0(1., 2.);
  for (int d : {+1, -1}) {
    CircleReference c(p0, 0.4, 1.5, 0.1, d);
    // Centre: R to the left (d = +1) or right of the initial heading.
    const Eigen::Vector2d centre = p0 + d * 1.5 * Eigen::Vector2d(-std::sin(0.4), std::cos(0.4));
    for (double t : {0., 10., 33., 90.}) {
      const RefSample s = c.sample(t);
      EXPECT_NEAR((s.w.head<2>() - centre).norm(), 1.5, 1e-12);
      EXPECT_NEAR(s.w(2), 0.4 + d * 0.1 / 1.5 * t, 1e-12);
    }
  }
}

TEST(References, MakeReferenceStartsOnTheHeadUnlessGivenAnOrigin) {
  Scenario s;
  s.initial.x_h = 0.3;
  s.initial.y_h = -0.4;
  s.initial.theta_1 = 1.;
  s.reference.kind = ReferenceKind::kRightTurn;
  EXPECT_TRUE(MakeReference(s)->sample(0.).w.head<2>().isApprox(Eigen::Vector2d(0.3, -0.4)));
  s.reference.origin = Eigen::Vector2d(0., 0.);
  EXPECT_TRUE(MakeReference(s)->sample(0.).w.head<2>().isZero());
  s.reference.kind = ReferenceKind::kOperator;
  s.reference.speed = 0.1;
  s.reference.turn_rate = 0.;
  s.reference.origin = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::unique_ptr<Reference> op = MakeReference(s);
  ASSERT_EQ(op->name(), "operator");
  op->sample(0.);
  const RefSample a = op->sample(10.);  // 1 m along the initial heading θ_1 = 1
  EXPECT_TRUE(a.w.isApprox(Eigen::Vector3d(0.3 + std::cos(1.), -0.4 + std::sin(1.), 1.)));
  s.reference.kind = ReferenceKind::kSineSec6;
  s.reference.vx = 0.15;
  const RefSample b = MakeReference(s)->sample(3.);  // L = 2nl = 1.2, b = 0.05 by default
  EXPECT_NEAR(b.w(1), -0.4 - 1.2 * std::sin(0.15), 1e-12);
}

}  // namespace
}  // namespace snakesim
