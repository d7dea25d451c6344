#include "deep_barrier.hpp"

#include <cmath>

namespace tendril::hertz_coulomb {

DeepBarrier make_deep_barrier(double offset, double min_size, double start, double strength) {
  DeepBarrier b;
  const double delta0 = start * min_size;
  if (!(strength > 0) || !(offset > delta0)) return b;
  b.reach = offset - delta0;
  // Force per c k at d = d_hat / 2: d_hat (ln 2 + 1/2); Hertz's force per k there: delta^(3/2).
  const double half = delta0 + 0.5 * b.reach;
  b.scale = strength * half * std::sqrt(half) / (b.reach * (std::log(2.0) + 0.5));
  return b;
}

HertzResponse deep_barrier(const DeepBarrier& b, double k, double offset, double delta) {
  const double d = offset - delta, dh = b.reach;
  if (!(b.reach > 0 && d > 0 && d < dh)) return {};
  const double ck = b.scale * k, e = d - dh, lg = std::log(d / dh);
  HertzResponse r;
  r.energy = -ck * e * e * lg;
  // F = dE/d delta = -dE/dd; dF/d delta = d^2E/dd^2.
  r.force = ck * (2.0 * e * lg + e * e / d);
  r.stiffness = -ck * (2.0 * lg + 4.0 * e / d - e * e / (d * d));
  return r;
}

}  // namespace tendril::hertz_coulomb
