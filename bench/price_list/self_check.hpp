#pragma once
// Checks of the price list's own measures against closed forms, run before every table (they
// take milliseconds): a wrong alignment or contact test would make every error column wrong.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "far_contact.hpp"
#include "shape_distance.hpp"

namespace tendril::price_list {

// A closed saddle-like curve of n nodes (radius a, out-of-plane amplitude b, m = 2).
inline std::vector<double> saddle(int n, double a, double b) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * M_PI * i / n;
    x.insert(x.end(), {a * std::cos(phi), a * std::sin(phi), b * std::cos(2 * phi)});
  }
  return x;
}

// Empty when all pass; otherwise what failed.
inline std::string self_check() {
  char buf[256];
  // 1. Concentric circles of radius a and a + delta: aligned RMS distance delta exactly (the
  //    coarse ring's nodes are nodes of the fine one, so resampling is exact).
  {
    const double a = 0.0095, delta = 1e-5;
    const double rms = aligned_rms_distance(saddle(64, a, 0), 64, saddle(256, a + delta, 0), 256);
    if (std::fabs(rms - delta) > 1e-9 * a) {
      std::snprintf(buf, sizeof buf, "circles %.3g apart: RMS %.6g", delta, rms);
      return buf;
    }
  }
  // 2. A rotated and shifted copy of the same saddle: distance 0 to round-off.
  {
    const std::vector<double> x = saddle(128, 0.0095, 0.003);
    std::vector<double> y(x.size());
    const double c = std::cos(0.7), s = std::sin(0.7), cb = std::cos(0.3), sb = std::sin(0.3);
    for (std::size_t i = 0; i < x.size(); i += 3) {
      const double u = c * x[i] - s * x[i + 1], v = s * x[i] + c * x[i + 1], w = x[i + 2];
      y[i] = u + 0.01, y[i + 1] = cb * v - sb * w - 0.02, y[i + 2] = sb * v + cb * w + 0.003;
    }
    const double rms = aligned_rms_distance(x, 128, y, 128);
    if (rms > 1e-12) {
      std::snprintf(buf, sizeof buf, "rotated copy: RMS %.3g", rms);
      return buf;
    }
  }
  // 3. The grid contact test against all pairs, on a saddle pinched so far segments are close.
  {
    const int n = 200;
    std::vector<double> x = saddle(n, 0.0095, 0.004);
    for (std::size_t i = 0; i < x.size(); i += 3) x[i] *= 0.06;  // squeezed in x: the far sides meet
    const double all = testing::far_segment_distance(x, n), grid = far_segment_distance_below(x, n, 4e-3);
    if (!(all < 4e-3) || grid != all) {
      std::snprintf(buf, sizeof buf, "contact test: grid %.9g, all pairs %.9g", grid, all);
      return buf;
    }
  }
  return {};
}

}  // namespace tendril::price_list
