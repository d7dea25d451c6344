#pragma once
// Hertz's law with the deep barrier (contact/hertz_coulomb/deep_barrier.hpp) written out from
// its definition, for the scene tests to compare runs with: overlap delta of a pair of contact
// distance `offset`, Hertz constant k, barrier from delta_0 = start min(r, h) on.
#include <cmath>

namespace hc_test {

struct DeepLaw {
  double k, offset, delta0, strength = 1.0;
  double d_hat() const { return offset - delta0; }
  double c() const {
    const double half = delta0 + 0.5 * d_hat();
    return strength * half * std::sqrt(half) / (d_hat() * (std::log(2.0) + 0.5));
  }
  double energy(double delta) const {
    const double d = offset - delta, e = d - d_hat();
    return 0.4 * k * std::pow(delta, 2.5) + (d < d_hat() ? -c() * k * e * e * std::log(d / d_hat()) : 0.0);
  }
  double force(double delta) const {
    const double d = offset - delta, e = d - d_hat();
    return k * std::pow(delta, 1.5) + (d < d_hat() ? c() * k * (2 * e * std::log(d / d_hat()) + e * e / d) : 0.0);
  }
  // The overlap at which the force carries `load` (the force rises from 0 to infinity on (0, offset)).
  double overlap_for(double load) const {
    double lo = 0, hi = offset;
    for (int i = 0; i < 200; ++i) (force(0.5 * (lo + hi)) < load ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  }
};

}  // namespace hc_test
