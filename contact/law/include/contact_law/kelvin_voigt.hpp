#pragma once
// Kelvin–Voigt normal force: the Hertz spring in parallel with a dashpot,
//   F = max(0, k delta^(3/2) + eta(delta) d(delta)/dt),
// never attractive (the dashpot may not pull the bodies together when they separate).
// Two ways to set the dashpot:
//   coefficient c [N s/m]: eta = c, the linear dashpot (restitution then depends on speed);
//   restitution e in (0, 1]: eta = alpha(e) sqrt(m* k) delta^(1/4) (Tsuji, Tanaka & Ishida,
//     Powder Technol. 71, 1992), whose restitution does not depend on the impact speed; alpha(e)
//     is found once by solving the dimensionless collision (restitution_alpha).
// m* is the pair's effective mass, 1/m* = 1/m_a + 1/m_b.
#include "contact_law/hertz.hpp"

namespace tendril::contact_law {

struct Damping {
  enum class Kind { none, coefficient, restitution };
  Kind kind = Kind::none;
  double coefficient = 0;  // c for Kind::coefficient
  double alpha = 0;        // alpha(e) for Kind::restitution
  double restitution = 1;  // e as given (Kind::restitution)
};

Damping no_damping();
Damping damping_coefficient(double c);
Damping damping_restitution(double e);  // throws std::invalid_argument outside (0, 1]

struct NormalForce {
  double elastic = 0;      // k delta^(3/2)
  double force = 0;        // the total, >= 0
  double d_delta = 0;      // dF/d delta
  double d_rate = 0;       // dF/d(d delta/dt)
  double dissipation = 0;  // power taken out of the motion: (F - elastic) * rate
  bool clamped = false;    // the dashpot would have pulled; F = 0
};

// delta: overlap (> 0 in contact), rate: its time derivative, effective_mass: m* (used by the
// restitution form only). extra: a further elastic term of the spring at this delta (its force
// and stiffness join k delta^(3/2) in `elastic` and `d_delta`; the dashpot stays Hertz's).
NormalForce kelvin_voigt(double k, const Damping& damping, double delta, double rate, double effective_mass,
                         const HertzResponse& extra = {});

// The restitution of the dimensionless Tsuji collision x'' = -max(0, x^(3/2) + alpha x^(1/4) x'),
// x(0) = 0, x'(0) = 1, and its inverse.
double restitution_of_alpha(double alpha);
double restitution_alpha(double e);

}  // namespace tendril::contact_law
