#include "newmark_settings.hpp"

#include <cmath>

namespace tendril::newmark {

constexpr double kDefaultRhoInfinity = 0.9;

Schema newmark_schema() {
  Schema s;
  dynamics::add_common_schema(s);
  s.real("beta", "-", "Newmark beta (default 1/4: constant average acceleration; with rho_infinity: from it)")
      .optional()
      .greater_than(0.0)
      .at_most(0.5);
  s.real("gamma", "-", "Newmark gamma (default 1/2: no numerical damping; > 1/2 damps high frequencies but is "
                       "first order; with rho_infinity: from it)")
      .optional()
      .at_least(0.5)
      .at_most(1.0);
  s.real("rho_infinity", "-", "generalized-alpha (Chung & Hulbert 1993): the spectral radius at h omega -> "
                              "infinity, 1 = constant average acceleration, 0 = high frequencies annihilated in "
                              "one step; second order for every value; sets alpha_m, alpha_f, beta, gamma "
                              "(default 0.9 unless beta or gamma is given)")
      .optional()
      .at_least(0.0)
      .at_most(1.0);
  s.string("newton", "full: factorize the effective tangent every iteration; modified: once per step; reuse: "
                     "keep the factorization across iterations and steps, refreshed when the residual "
                     "contracts by less than tangent_reuse.contraction per iteration, the step size changed "
                     "by more than 20 % since it was made, or a step was rejected; krylov: assemble the "
                     "tangent every iteration and solve it by GMRES preconditioned with the kept "
                     "factorization, factorizing anew only when GMRES does not converge")
      .one_of({"full", "modified", "reuse", "krylov"})
      .defaults(std::string("full"));
  s.real("tangent_reuse.contraction", "-", "with newton: reuse, factorize anew when |r_k| > this * |r_k-1|")
      .defaults(0.5)
      .greater_than(0.0);
  s.real("krylov.tolerance", "-", "with newton: krylov, GMRES's relative residual |r - S d| / |r|")
      .defaults(1e-3)
      .greater_than(0.0)
      .less_than(1.0);
  s.integer("krylov.max_iterations", "with newton: krylov, GMRES iterations before the tangent is factorized anew")
      .defaults(std::int64_t(20))
      .at_least(1);
  s.integer("max_iterations", "Newton iterations before the step is rejected").defaults(std::int64_t(12)).at_least(1);
  s.real("tolerance", "-", "converged when |residual| <= tolerance * max(|f_ext|, |g incl. reactions|, |inertia|)")
      .defaults(1e-8)
      .non_negative();
  s.real("increment_tolerance", "-", "or when the Newton correction <= this times the step's increment")
      .defaults(1e-12)
      .non_negative();
  s.boolean("adaptive", "adapt dt to the local error estimate and the Newton iteration count").defaults(true);
  s.real("error_tolerance", "-", "accepted local error: h^2 |beta - 1/6| |a_n+1 - a_n| <= error_tolerance * "
                                 "length_scale (translations) or error_tolerance rad (rotations)")
      .defaults(1e-4)
      .positive();
  s.string("rotation_error", "how rotations enter the local error norm: radians, or gyration (as the "
                             "displacement sqrt(dTheta^T J dTheta / m) at the node's radius of gyration, over "
                             "length_scale; rad where the node has no free translational mass)")
      .one_of({"radians", "gyration"})
      .defaults(std::string("radians"));
  s.integer("desired_iterations", "Newton iterations per step above which adaptive steps stop growing")
      .defaults(std::int64_t(4))
      .at_least(1);
  s.string("indefinite", "when the effective tangent is not positive definite: reject (reject the step and retry "
                         "with a smaller dt, so that an instability is followed, not damped out: docs/dynamics.md) or ldlt "
                         "(switch the solver to LDL^T until a factorization finds it definite again)")
      .one_of({"ldlt", "reject"})
      .defaults(std::string("reject"));
  s.boolean("line_search", "halve a Newton correction that raised the residual (up to 4 times) before "
                           "iterating on: contacts flipping between iterates otherwise make Newton cycle").defaults(true);
  s.boolean("log_newton", "log the residual of every Newton iteration (to study convergence)").defaults(false);
  s.boolean("log_error", "log every step's error estimate split by body into translations and rotations, with "
                         "the largest DOF (to see what limits the step)").defaults(false);
  return s;
}

NewmarkSettings read_settings(const Params& p) {
  NewmarkSettings s;
  s.common = dynamics::read_common(p);
  if (!p.has("beta") && !p.has("gamma")) {
    // Chung & Hulbert (1993), eq. 25: second order, high-frequency dissipation maximal for
    // the given spectral radius, low-frequency dissipation minimal. The default 0.9 damps
    // the unresolved modes that CAA keeps ringing forever (docs/dynamics.md, "Step size").
    const double r = p.has("rho_infinity") ? p.real("rho_infinity") : kDefaultRhoInfinity;
    s.rho_infinity = r;
    s.alpha_m = (2 * r - 1) / (r + 1);
    s.alpha_f = r / (r + 1);
    s.gamma = 0.5 - s.alpha_m + s.alpha_f;
    s.beta = 0.25 * (1 - s.alpha_m + s.alpha_f) * (1 - s.alpha_m + s.alpha_f);
  } else {
    if (p.has("rho_infinity"))
      throw InputError(p.where("rho_infinity"), std::string(p.has("beta") ? "beta" : "gamma") +
                                                    " and rho_infinity both given: rho_infinity sets beta and gamma");
    s.beta = p.has("beta") ? p.real("beta") : 0.25;
    s.gamma = p.has("gamma") ? p.real("gamma") : 0.5;
  }
  const std::string& newton = p.string("newton");
  s.tangent = newton == "reuse"    ? NewmarkSettings::Tangent::Reuse
              : newton == "krylov" ? NewmarkSettings::Tangent::Krylov
              : newton == "modified" ? NewmarkSettings::Tangent::Modified
                                     : NewmarkSettings::Tangent::Full;
  s.modified_newton = s.tangent == NewmarkSettings::Tangent::Modified;
  s.reuse_contraction = p.real("tangent_reuse.contraction");
  if (!(s.reuse_contraction < 1.0))
    throw InputError(p.where("tangent_reuse.contraction"), "must be below 1: a residual that does not shrink "
                                                           "would be accepted as progress");
  s.krylov_tolerance = p.real("krylov.tolerance");
  s.krylov_max_iterations = int(p.integer("krylov.max_iterations"));
  s.max_iterations = int(p.integer("max_iterations"));
  s.tolerance = p.real("tolerance");
  s.increment_tolerance = p.real("increment_tolerance");
  s.adaptive = p.boolean("adaptive");
  s.error_tolerance = p.real("error_tolerance");
  s.desired_iterations = int(p.integer("desired_iterations"));
  s.rotation_error = p.string("rotation_error") == "gyration" ? NewmarkSettings::RotationError::Gyration
                                                              : NewmarkSettings::RotationError::Radians;
  s.indefinite_ldlt = p.string("indefinite") == "ldlt";
  s.log_newton = p.boolean("log_newton");
  s.line_search = p.boolean("line_search");
  s.log_error = p.boolean("log_error");
  if (!s.common.dt) throw InputError(p.origin(), "newmark needs dt (the initial or fixed time step)");
  if (s.tolerance == 0.0 && s.increment_tolerance == 0.0)
    throw InputError(p.where("tolerance"), "tolerance and increment_tolerance are both 0: Newton could never converge");
  if (s.adaptive && std::abs(s.beta - 1.0 / 6.0) < 1e-3)
    throw InputError(p.has("beta") ? p.where("beta") : p.origin(), "beta = 1/6 makes the local error estimate h^2 (beta - 1/6) da vanish; "
                                      "use adaptive: false");
  return s;
}

}  // namespace tendril::newmark
