#include "newton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tendril/error.hpp>

#include "rigid_modes.hpp"
#include "vector_ops.hpp"

namespace tendril::statics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Size of the model's reference configuration (bounding-box diagonal).
double model_size(const Model& m) {
  const auto& X = m.reference_positions();
  double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  for (std::size_t i = 0; i < X.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], X[i]);
    hi[i % 3] = std::max(hi[i % 3], X[i]);
  }
  double d2 = 0;
  for (int k = 0; k < 3; ++k) d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
  return d2 > 0 ? std::sqrt(d2) : 1.0;
}

// Force scale of the residual test: the applied loads or the internal forces including the
// reactions, whichever is larger (a purely displacement-driven problem has f_ext = 0).
double force_scale(const System& sys) {
  return std::max(norm(sys.external_force()), norm(sys.internal_force_all_dofs()));
}

// An unloaded, stress-free state has a residual at round-off level, where a relative test
// cannot pass. Below this absolute floor, the force that moves the stiffest DOF by 1e-12 of
// the model size, the residual counts as zero: at once when nothing is loaded, else only after
// an iteration (accepted at the start, it left a small load on a stiff beam unsolved: the tip
// 2e-4 L off).
double roundoff_floor(const System& sys) {
  double kmax = 0;
  const SparseMatrix& K = sys.tangent();
  for (int j = 0; j < K.n && !K.value.empty(); ++j) {
    const int p = K.find(j, j);  // either storage (upper triangle or full)
    if (p >= 0) kmax = std::max(kmax, std::fabs(K.value[p]));
  }
  return 1e-12 * kmax * model_size(sys.model());
}

}  // namespace

bool Newton::residual_small(double* residual_norm, int iteration) const {
  const double r = norm(sys_.residual());
  if (residual_norm) *residual_norm = r;
  if (!std::isfinite(r)) return false;
  if (opt_.tolerance <= 0.0 || r <= opt_.tolerance * force_scale(sys_)) return true;
  // The round-off floor counts only after a correction was made in this step, so a load below
  // it still gets one Newton iteration; or at once when nothing is loaded (a stress-free start,
  // possibly with a singular tangent, or a path driven by growth or prescribed motion alone).
  return (iteration > 0 || !(norm(sys_.external_force()) > 0.0)) && r <= roundoff_floor(sys_);
}

void Newton::evaluate(bool tangent) {
  tangent_current_ = false;
  sys_.evaluate(tangent);
  tangent_current_ = tangent;
}

bool Newton::factorize(int& negative_pivots, std::string& why) {
  factor_valid_ = false;
  // Before the run's first factorization (the tangent at the start, inside the step, so no
  // extra contact search): a rigid motion nothing resists is refused with its name; a solve
  // would fail, or return an arbitrary rigid part.
  if (!rigid_motions_checked_) {
    rigid_motions_checked_ = true;
    refuse_free_rigid_motions(sys_);
  }
  if (back_to_cholesky_) {
    run_.log("static: tangent positive definite again; switching the solver back to Cholesky");
    sys_.solver().set_kind(Factorization::Cholesky);
    back_to_cholesky_ = false;
    definite_in_a_row_ = 0;
  }
  FactorResult f = sys_.factorize(sys_.tangent());
  ++run_.stats().factorizations;
  if (!f.ok && sys_.solver().kind() == Factorization::Cholesky) {
    // Past a limit point (or at an unstressed, singular start) the tangent is indefinite:
    // continue with LDLᵀ, which also reports the inertia the arc-length predictor can use.
    run_.log("static: tangent not positive definite (column " + std::to_string(f.failed_column) +
             "); switching the solver to LDL^T");
    sys_.solver().set_kind(Factorization::LDLT);
    f = sys_.factorize(sys_.tangent());
    ++run_.stats().factorizations;
  }
  negative_pivots = f.negative_pivots;
  if (!f.ok) {
    why = "factorization failed: " + f.message;
    return false;
  }
  // Back to Cholesky (supernodal, about ten times faster on a large shell) once LDL^T has seen
  // a positive definite tangent three times in a row: the path has left the unstable branch.
  // The switch happens at the next factorization (changing the kind drops the current factor).
  if (sys_.solver().kind() == Factorization::LDLT) {
    definite_in_a_row_ = f.negative_pivots == 0 ? definite_in_a_row_ + 1 : 0;
    back_to_cholesky_ = definite_in_a_row_ >= 3;
  }
  factor_valid_ = true;
  factor_pattern_ = sys_.tangent().pattern_id;
  factor_negative_pivots_ = f.negative_pivots;
  return true;
}

std::vector<double> Newton::load_direction() {
  evaluate(true);
  int neg = 0;
  std::string why;
  if (!factorize(neg, why)) return {};
  std::vector<double> x;
  sys_.solve(load_rate(), x);
  return x;
}

std::vector<double> Newton::load_rate() {
  if (!opt_.rate_by_difference) return sys_.external_force_rate();
  // Forward difference of R(q, t) = f_ext(t) - g(q, t) at fixed free DOFs. evaluate(false)
  // leaves the assembled tangent alone, so the factorization in use stays consistent.
  const double t = sys_.time(), delta = 1e-7 * std::max(1.0, std::abs(t));
  const std::vector<double> R0 = sys_.residual();
  sys_.set_time(t + delta);
  sys_.evaluate(false);
  std::vector<double> r = sys_.residual();
  sys_.set_time(t);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = (r[i] - R0[i]) / delta;
  return r;
}

double Newton::trial(const StepProgress& step, const std::vector<double>& dq, double dt, double alpha) {
  sys_.set_time(step.t0 + step.dt + alpha * dt);
  sys_.apply_increment(dq, alpha);
  try {
    evaluate(!opt_.reuse_tangent);  // a kept factorization needs forces only
  } catch (const Error&) {
    return kInf;  // e.g. a non-finite internal force: treated as a rejected trial
  }
  const double r = norm(sys_.residual());
  return std::isfinite(r) ? r : kInf;
}

// The line search (Crisfield 1991, Non-linear finite element analysis of solids and structures,
// vol. 1, sec. 9.3): s(a) = dq . R(q + a dq) is minus the derivative of the potential along
// the step, s(0) = dq^T K dq > 0 for a positive definite tangent. The full step, already
// evaluated, is kept when the residual norm fell, or when |s(1)| <= 0.8 s(0) (the energy is near
// its minimum along dq), or when s(1) > 0 (the energy still falls at a = 1). Otherwise the
// root of s in (0, 1) is found by regula falsi with the Illinois modification, at most six
// trials, and the first trial with |s| <= 0.8 s(0) is taken. A non-finite trial halves a.
// Backtracking on |R| alone stalled Newton on beams and thin shells, whose residual norm can
// rise on a step that lowers the energy (a tip load on a cantilever took 24 iterations).
double Newton::line_search(const StepProgress& step, const std::vector<double>& dq, double dt,
                           const std::vector<double>& R0, double r0, const System::Configuration& base, double& r) {
  const double s0 = dot(dq, R0);
  double alpha = 1.0;
  auto retry = [&](double a) {
    sys_.set_configuration(base);
    r = trial(step, dq, dt, a);
    return a;
  };
  for (int halvings = 0; !std::isfinite(r) && halvings < 10; ++halvings) alpha = retry(0.5 * alpha);
  if (!std::isfinite(r) || r <= r0) return alpha;
  if (dt != 0.0 || !(s0 > 0)) {
    // A correction that also moves the load (displacement, arc length) or an indefinite
    // tangent has no energy slope to follow: backtracking on |R| (Armijo test, halving), and
    // the best trial when none passes.
    double best_alpha = alpha, best_r = r;
    for (int ls = 0; ls < 10 && !(r <= (1.0 - 1e-4 * alpha) * r0); ++ls) {
      retry(alpha *= 0.5);
      if (r < best_r) best_r = r, best_alpha = alpha;
    }
    if (!(r <= (1.0 - 1e-4 * alpha) * r0) && best_alpha != alpha) alpha = retry(best_alpha);
    return alpha;
  }
  const double slack = 0.8 * s0;
  double s = dot(dq, sys_.residual());
  if (s >= 0 || std::fabs(s) <= slack) return alpha;
  double a_lo = 0.0, s_lo = s0, a_hi = alpha, s_hi = s;
  int last_side = 0;
  for (int it = 0; it < 6; ++it) {
    const double a = std::clamp((a_lo * s_hi - a_hi * s_lo) / (s_hi - s_lo), a_lo + 0.05 * (a_hi - a_lo),
                                a_hi - 0.05 * (a_hi - a_lo));
    alpha = retry(a);
    if (!std::isfinite(r)) return retry(0.5 * a_hi);
    s = dot(dq, sys_.residual());
    if (std::fabs(s) <= slack) return alpha;
    if (s > 0) {
      a_lo = a, s_lo = s;
      if (last_side == 1) s_hi *= 0.5;
      last_side = 1;
    } else {
      a_hi = a, s_hi = s;
      if (last_side == -1) s_lo *= 0.5;
      last_side = -1;
    }
  }
  return alpha;
}

NewtonResult Newton::solve(PathMethod& method, StepProgress& step) {
  NewtonResult res = iterate(method, step);
  if (!res.converged) factor_valid_ = false;  // the caller restores the state: start afresh
  return res;
}

NewtonResult Newton::iterate(PathMethod& method, StepProgress& step) {
  NewtonResult res;
  const int n = sys_.num_equations();
  step.dt = 0.0;
  step.dq.assign(n, 0.0);
  method.begin(step);
  sys_.set_time(step.t0 + step.dt);
  // Whether iteration k factorizes (see newton.hpp): always in full Newton; with reuse when the
  // kept factorization is missing, stale in pattern or not what the method needs, or when the
  // residual contracted too little or the step takes long. The first iteration of
  // displacement and arc-length control imposes the step (the residual grows from ~0), so it
  // is not compared.
  const int first_compared = method.line_search_allowed(0) ? 1 : 2;
  auto needs_factorization = [&](int k, double r, double r_previous) {
    if (!opt_.reuse_tangent || !factor_valid_ || method.needs_current_tangent(k)) return true;
    if (opt_.refactor_each_step && k == 0) return true;
    if (sys_.tangent().pattern_id != factor_pattern_) return true;
    if (k < first_compared) return false;
    const double rate = r / r_previous;
    if (rate > opt_.reuse_contraction) return true;
    // Past reuse_iterations: keep the factorization only if, at the observed rate, at most
    // two more iterations reach the tolerance.
    if (k >= opt_.reuse_iterations && opt_.tolerance > 0.0) {
      const double target = std::max(opt_.tolerance * force_scale(sys_), roundoff_floor(sys_));
      return !(rate > 0.0) || r * rate * rate > target;
    }
    return false;
  };
  try {
    evaluate(!opt_.reuse_tangent || !factor_valid_ || method.needs_current_tangent(0) || opt_.refactor_each_step);
  } catch (const Error& e) {
    res.failure = e.what();
    return res;
  }
  std::vector<double> dq_R, dq_r, dq;
  double last_correction = kInf, r_previous = kInf;
  for (int k = 0;; ++k) {
    // --- convergence test at the current iterate ---
    const bool residual_ok = residual_small(&res.residual_norm, k);
    if (!std::isfinite(res.residual_norm)) {
      res.failure = "residual is not finite";
      return res;
    }
    const bool increment_ok =
        opt_.increment_tolerance <= 0.0 ||
        (k > 0 && last_correction <= opt_.increment_tolerance * std::max(norm(step.dq), 1e-300));
    if (residual_ok && increment_ok && method.constraint_met(step)) {
      res.converged = true;
      return res;
    }
    if (k == opt_.max_iterations) {
      res.failure = "no convergence in " + std::to_string(k) + " iterations (residual " +
                    std::to_string(res.residual_norm) + ")";
      return res;
    }
    res.iterations = k + 1;
    ++run_.stats().newton_iterations;

    // --- linearization: K δq = R + δt r ---
    int negative_pivots = factor_negative_pivots_;
    if (n > 0 && needs_factorization(k, res.residual_norm, r_previous)) {
      if (!tangent_current_) {
        try {
          evaluate(true);
        } catch (const Error& e) {
          res.failure = e.what();
          return res;
        }
      }
      if (!factorize(negative_pivots, res.failure)) return res;
    }
    r_previous = res.residual_norm;
    const std::vector<double> R = sys_.residual();
    if (n > 0) sys_.solve(R, dq_R); else dq_R.clear();
    dq_r.clear();
    if (method.needs_load_direction() && n > 0) {
      try {
        sys_.solve(load_rate(), dq_r);
      } catch (const Error& e) {
        res.failure = std::string("load rate: ") + e.what();
        return res;
      }
    }
    double dt = 0.0;
    if (!method.load_correction(step, Linearization{k, dq_R, dq_r, negative_pivots}, dt)) {
      res.failure = std::string(method.name()) + " constraint has no solution";
      return res;
    }
    dq = dq_R;
    if (!dq_r.empty()) axpy(dt, dq_r, dq);

    // --- update: the full Newton step unless it fails, then a line search on the energy slope ---
    // (Not when the residual is already small and only the constraint is left to meet.)
    const bool search = line_search_ && method.line_search_allowed(k) && !residual_ok;
    const System::Configuration base = search ? sys_.configuration() : System::Configuration{};
    const double r0 = res.residual_norm;
    double alpha = 1.0, r = trial(step, dq, dt, alpha);
    if (search) alpha = line_search(step, dq, dt, R, r0, base, r);
    if (!std::isfinite(r)) {
      res.failure = "the Newton update gives a non-finite residual";
      return res;
    }
    axpy(alpha, dq, step.dq);
    step.dt += alpha * dt;
    last_correction = alpha * norm(dq);
  }
}

}  // namespace tendril::statics
