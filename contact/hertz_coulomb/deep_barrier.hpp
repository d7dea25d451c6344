#pragma once
// The deep-contact barrier: Hertz's law assumes the overlap is small against the bodies; once it
// is a good part of a filament's radius or a sheet's thickness (a soft sheet stretched tight
// over a bundle presses that deep at equilibrium) nothing in Hertz's law keeps a centre line
// from reaching the other body's middle surface and passing through. Beyond the overlap
// delta_0 = start * min(r, h) the law adds the barrier (Li et al., "Incremental potential
// contact", ACM TOG 39, 2020) in the distance d = offset - delta between centre line and middle
// surface, d_hat = offset - delta_0:
//   E_b = -c k (d - d_hat)^2 ln(d / d_hat)   for 0 < d < d_hat, else 0,
// C2 at d_hat (it adds nothing at shallow overlaps) and unbounded as d -> 0. c is set so that
// half way, d = d_hat / 2, the barrier's force equals `strength` times Hertz's force there.
// Proportional to the Hertz constant k, so a sum of contacts at one depth (a line contact's
// samples) has the barrier of their summed constant.
#include "hertz.hpp"

namespace tendril::hertz_coulomb {

struct DeepBarrier {
  double reach = 0;  // d_hat: the barrier acts at distances below it (0: no barrier)
  double scale = 0;  // c (m^(1/2)): E_b = -c k (d - d_hat)^2 ln(d / d_hat)
};

// offset: the pair's contact distance; min_size: min(r, h) of its two sides; start in (0, 1):
// delta_0 / min(r, h); strength >= 0 (0: no barrier).
DeepBarrier make_deep_barrier(double offset, double min_size, double start, double strength);

// The barrier's energy, force (along the overlap delta) and stiffness d force / d delta for the
// Hertz constant k at overlap delta = offset - d. Zero outside 0 < d < d_hat.
HertzResponse deep_barrier(const DeepBarrier& b, double k, double offset, double delta);

}  // namespace tendril::hertz_coulomb
