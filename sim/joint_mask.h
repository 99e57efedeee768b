#pragma once
// Which joints are failed (free, passive: τ_i ≡ 0, paper Sec. IV). Index i = 0..n−2 is joint i+1.
#include <vector>

namespace snakesim {

using JointMask = std::vector<bool>;

inline int CountFailed(const JointMask& m) {
  int c = 0;
  for (bool b : m) c += b ? 1 : 0;
  return c;
}

}  // namespace snakesim
