// Friction histories written for a checkpoint read back to the bit.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <contact_law/friction.hpp>

namespace cl = tendril::contact_law;

TEST(FrictionHistory, RoundTripsToTheBit) {
  const cl::FrictionHistory a{cl::Vec3(0.1, -std::nextafter(1.0 / 3.0, 1.0), 1e-300), true};
  const cl::FrictionHistory b{cl::Vec3(M_PI, -0.0, 7.25), false};
  std::vector<double> h = {42.0};
  cl::append_history(a, h);
  cl::append_history(b, h);
  ASSERT_EQ(h.size(), 1u + 2u * cl::history_values);
  const cl::FrictionHistory ra = cl::read_history(h.data() + 1);
  const cl::FrictionHistory rb = cl::read_history(h.data() + 1 + cl::history_values);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(ra.anchor[i], a.anchor[i]);
    EXPECT_EQ(rb.anchor[i], b.anchor[i]);
  }
  EXPECT_TRUE(ra.sliding);
  EXPECT_FALSE(rb.sliding);
}
