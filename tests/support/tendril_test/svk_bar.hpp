#pragma once
// The closed form of a straight St. Venant-Kirchhoff bar, shared by the truss and tie tests:
// the force it transmits at stretch s is N(s) = EA s (s^2 - 1) / 2.
#include <cmath>

namespace tendril::testing {

inline double svk_bar_force(double EA, double stretch) { return EA * stretch * (stretch * stretch - 1) / 2; }

// Inverse on the stable branch s > 1/sqrt(3) (where dN/ds > 0), by bisection.
inline double svk_bar_stretch(double EA, double N) {
  double lo = 1 / std::sqrt(3.0), hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (svk_bar_force(EA, mid) < N ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace tendril::testing
