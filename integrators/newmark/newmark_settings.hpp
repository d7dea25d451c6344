#pragma once
// Parameters of the "newmark" integrator: the scheme (beta, gamma), Newton, step control,
// plus everything dynamic runs share (integrators/dynamics_common/dynamics_settings.hpp).
#include <optional>

#include <tendril/params.hpp>

#include "dynamics_settings.hpp"

namespace tendril::newmark {

struct NewmarkSettings {
  dynamics::CommonSettings common;
  double beta = 0.25, gamma = 0.5;  // constant average acceleration
  // Generalized-alpha (Chung & Hulbert 1993, in the form of Arnold & Bruls 2007): the Newmark
  // relations act on pseudo-accelerations ah with (1 - alpha_m) ah1 + alpha_m ah0 =
  // (1 - alpha_f) a1 + alpha_f a0. alpha_m == alpha_f: plain Newmark (ah = a).
  double alpha_m = 0.0, alpha_f = 0.0;
  std::optional<double> rho_infinity;  // spectral radius at h omega -> infinity, when given
  bool generalized_alpha() const { return alpha_m != alpha_f; }
  // full: factorize every iteration; modified: once per step; reuse: keep the factorization
  // across iterations and steps until Newton contracts too slowly (newmark_step.cpp).
  enum class Tangent { Full, Modified, Reuse, Krylov } tangent = Tangent::Full;
  bool modified_newton = false;     // Tangent::Modified
  double reuse_contraction = 0.5;   // reuse: refactorize when |r_k| > this * |r_k-1|
  double krylov_tolerance = 1e-3;   // krylov: GMRES's relative residual
  int krylov_max_iterations = 20;   // krylov: GMRES iterations before factorizing anew
  int max_iterations = 12;
  double tolerance = 1e-8;            // relative residual
  double increment_tolerance = 1e-12; // relative Newton correction
  bool adaptive = true;
  double error_tolerance = 1e-4;      // local error / length_scale (translations), rad (rotations)
  int desired_iterations = 4;
  // How a rotation error enters the error norm: in rad (radians, default) or as the
  // displacement at the node's radius of gyration (gyration).
  enum class RotationError { Gyration, Radians } rotation_error = RotationError::Radians;
  bool indefinite_ldlt = false;       // indefinite effective tangent: LDL^T (else reject the step)
  bool line_search = true;            // halve a Newton correction that raised the residual
  bool log_newton = false;            // log every Newton iteration's residual
  bool log_error = false;             // log each body's share of every step's error estimate
};

Schema newmark_schema();
NewmarkSettings read_settings(const Params& p);

}  // namespace tendril::newmark
