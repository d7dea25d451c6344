#include "path_methods.hpp"

#include <cmath>

#include "vector_ops.hpp"

namespace tendril::statics {

// ---- displacement control ----

bool DisplacementControl::load_correction(const StepProgress& s, const Linearization& lin, double& dt) {
  // The control component of δq = K⁻¹R + δt K⁻¹r must bring Δq_c to h.
  const int c = control_.equation;
  const double missing = s.h - s.dq[c];
  const double per_t = lin.dq_load[c];
  if (!(std::abs(per_t) > 0.0) || !std::isfinite(per_t)) return false;  // load does not move the DOF
  dt = (missing - lin.dq_residual[c]) / per_t;
  return std::isfinite(dt);
}

bool DisplacementControl::constraint_met(const StepProgress& s) const {
  return std::abs(s.dq[control_.equation] - s.h) <= 1e-10 * std::abs(s.h);
}

// ---- arc length ----

double ArcLength::predictor_sign(const Linearization& lin) const {
  if (rule_ == PredictorSign::Determinant) {
    // sign(det K) = (-1)^(number of negative pivots): t increases while the tangent is
    // positive definite and decreases between a maximum and a minimum of the load.
    return lin.negative_pivots % 2 == 0 ? 1.0 : -1.0;
  }
  // Continue in the direction of the previous step: the predictor (K⁻¹r, 1) scaled by +-1 must
  // make an acute angle with the last increment (Feng, Perić & Owen, Comput. Struct. 58 (1996)).
  if (!have_previous_) return 1.0;
  const double c = dot(lin.dq_load, previous_dq_) + psi_ * psi_ * previous_dt_;
  return c >= 0.0 ? 1.0 : -1.0;
}

bool ArcLength::load_correction(const StepProgress& s, const Linearization& lin, double& dt) {
  const double ds = s.h, psi2 = psi_ * psi_;
  if (lin.iteration == 0) {
    // Predictor along the tangent (K⁻¹r, 1), length ds.
    const double len = std::sqrt(dot(lin.dq_load, lin.dq_load) + psi2);
    if (!(len > 0.0) || !std::isfinite(len)) return false;
    dt = predictor_sign(lin) * ds / len;
    return true;
  }
  // Corrector: with u = Δq + K⁻¹R the new increment is u + δt K⁻¹r; the constraint
  // |u + δt K⁻¹r|² + ψ²(Δt + δt)² = ds² is a quadratic a δt² + b δt + c = 0.
  std::vector<double> u = s.dq;
  axpy(1.0, lin.dq_residual, u);
  const double a = dot(lin.dq_load, lin.dq_load) + psi2;
  const double b = 2.0 * (dot(u, lin.dq_load) + psi2 * s.dt);
  const double c = dot(u, u) + psi2 * s.dt * s.dt - ds * ds;
  const double disc = b * b - 4.0 * a * c;
  if (!(a > 0.0) || !(disc >= 0.0)) return false;  // no real root: cut the step (Crisfield)
  // Roots without cancellation.
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double r1 = q / a, r2 = q != 0.0 ? c / q : r1;
  // Of the two, take the one whose new increment keeps the closest direction to the current
  // one (largest cosine), which excludes going back along the path.
  auto cosine = [&](double r) {
    const double dt_new = s.dt + r;
    return dot(s.dq, u) + r * dot(s.dq, lin.dq_load) + psi2 * s.dt * dt_new;
  };
  dt = cosine(r1) >= cosine(r2) ? r1 : r2;
  return std::isfinite(dt);
}

bool ArcLength::constraint_met(const StepProgress& s) const {
  const double len = std::sqrt(dot(s.dq, s.dq) + psi_ * psi_ * s.dt * s.dt);
  return std::abs(len - s.h) <= 1e-6 * s.h;
}

void ArcLength::accepted(const StepProgress& s) {
  previous_dq_ = s.dq;
  previous_dt_ = s.dt;
  have_previous_ = true;
}

}  // namespace tendril::statics
