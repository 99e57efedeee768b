#pragma once
// Angle helpers. Headings are compared wrapped to (−π, π] (model.md "Heading convention").
#include <cmath>

namespace snakesim {

// a wrapped to (−π, π].
inline double WrapAngle(double a) {
  double r = std::remainder(a, 2. * M_PI);  // [−π, π]
  if (r <= -M_PI) r += 2. * M_PI;
  return r;
}

// The whole turns between a and WrapAngle(a): a = WrapAngle(a) + 2π · Winding(a).
inline int Winding(double a) { return static_cast<int>(std::lround((a - WrapAngle(a)) / (2. * M_PI))); }

}  // namespace snakesim
