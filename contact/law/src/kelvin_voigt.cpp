#include "contact_law/kelvin_voigt.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tendril::contact_law {

Damping no_damping() { return {}; }

Damping damping_coefficient(double c) {
  if (!(c >= 0)) throw std::invalid_argument("damping coefficient must be >= 0");
  Damping d;
  d.kind = c > 0 ? Damping::Kind::coefficient : Damping::Kind::none;
  d.coefficient = c;
  return d;
}

Damping damping_restitution(double e) {
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("restitution must lie in (0, 1]");
  Damping d;
  d.restitution = e;
  if (e == 1) return d;
  d.kind = Damping::Kind::restitution;
  d.alpha = restitution_alpha(e);
  return d;
}

NormalForce kelvin_voigt(double k, const Damping& damping, double delta, double rate, double effective_mass,
                         const HertzResponse& extra) {
  NormalForce f;
  if (!(delta > 0)) return f;
  const double root = std::sqrt(delta);
  f.elastic = k * delta * root + extra.force;
  double eta = 0, deta = 0;  // eta(delta) and d eta / d delta
  if (damping.kind == Damping::Kind::coefficient) {
    eta = damping.coefficient;
  } else if (damping.kind == Damping::Kind::restitution) {
    const double q = std::sqrt(std::sqrt(delta));  // delta^(1/4)
    const double c = damping.alpha * std::sqrt(effective_mass * k);
    eta = c * q;
    deta = 0.25 * c * q / delta;
  }
  const double total = f.elastic + eta * rate;
  if (total <= 0) {
    f.clamped = true;
    f.dissipation = -f.elastic * rate;  // the stored energy released without return
    return f;
  }
  f.force = total;
  f.d_delta = 1.5 * k * root + extra.stiffness + deta * rate;
  f.d_rate = eta;
  f.dissipation = eta * rate * rate;
  return f;
}

double restitution_of_alpha(double alpha) {
  // RK4 on (x, v); the force is zero once x <= 0 (separated), so the exit speed is v then.
  auto accel = [alpha](double x, double v) {
    if (x <= 0) return 0.0;
    return -std::max(0.0, x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v);
  };
  const double h = 2e-4;
  double x = 0, v = 1;
  for (long step = 0; step < 50000000L; ++step) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0 && step > 0) return std::max(0.0, -vn);
    // The dashpot clamps to zero force while still overlapping: the rest is free flight.
    if (vn < 0 && accel(xn, vn) == 0 && xn > 0) return -vn;
    x = xn;
    v = vn;
  }
  return 0;
}

double restitution_alpha(double e) {
  if (e >= 1) return 0;
  // restitution_of_alpha decreases monotonically in alpha: bracket, then bisect.
  double lo = 0, hi = 0.5;
  while (restitution_of_alpha(hi) > e) {
    lo = hi;
    hi *= 2;
    if (hi > 1e4) throw std::invalid_argument("restitution too small to reach");
  }
  for (int it = 0; it < 40 && hi - lo > 1e-10 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of_alpha(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace tendril::contact_law
