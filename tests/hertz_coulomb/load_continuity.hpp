#pragma once
// Continuity of a line contact's load through parallel: an end node's force at tilt +t and -t
// differs by O(t), the difference halving with t (a jump between the end nodes would not shrink).
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

namespace hc_test {

inline void expect_end_force_continuous_through_parallel(const std::function<double(double)>& end_force, double F) {
  double last = 0;
  for (double t : {4e-4, 2e-4, 1e-4}) {
    const double jump = std::abs(end_force(t) - end_force(-t));
    EXPECT_LT(jump, 0.2 * F);
    if (last > 0) { EXPECT_NEAR(last / jump, 2.0, 0.05); }
    last = jump;
  }
}

}  // namespace hc_test
