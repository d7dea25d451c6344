#pragma once
// The "explicit" integrator: central difference (explicit Newmark, beta = 0, gamma = 1/2)
// with lumped mass, for comparison with "newmark" on the same scenes.
//   u1 = u0 + h v0 + h^2/2 a0;  a1 = M^-1 (f_ext - g(u1) - C v1);  v1 = v0 + h/2 (a0 + a1)
// Rotations by the explicit material update of Simo & Vu-Quoc (1988) with beta = 0:
//   R1 = R0 exp(h Omega0 + h^2/2 A0),  J A1 + Omega1 x J Omega1 = R1^T m1,  Omega1 = Omega0 + h/2 (A0 + A1),
// the implicit gyroscopic term solved per node by fixed-point iteration. The step is
// safety x 2 / omega_max, omega_max^2 the largest eigenvalue of M^-1 K by power iteration.
#include <tendril/run.hpp>

#include "dynamics_settings.hpp"

namespace tendril::explicit_dynamics {

struct ExplicitSettings {
  dynamics::CommonSettings common;
  double safety = 0.8;
  int estimate_every = 100;  // re-estimate the stable step every N steps (0: only at the start)
};

Schema explicit_schema();
ExplicitSettings read_settings(const Params& p);

class ExplicitIntegrator final : public Integrator {
 public:
  explicit ExplicitIntegrator(ExplicitSettings s) : s_(std::move(s)) {}
  void run(Run& run) override;

 private:
  ExplicitSettings s_;
};

}  // namespace tendril::explicit_dynamics
