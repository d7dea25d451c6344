#pragma once
// Newton iterations of one static step, shared by every path-following method: assemble,
// factorize (switching to LDLᵀ when the tangent is not positive definite), solve for K⁻¹R and
// K⁻¹r, let the method pick δt, and apply the correction with a backtracking line search on
// the residual norm.
//
// With reuse_tangent the iteration is a modified Newton method with automatic refresh: the
// last factorization is kept, across iterations and steps, and only forces are assembled,
// until one of
//  - the residual contracted by less than reuse_contraction in the last iteration
//    (|R_k| > c |R_k-1|; the first iteration of displacement and arc-length control, which
//    imposes the step, is not compared);
//  - the step has taken reuse_iterations iterations and, at the observed rate, two more
//    would not reach the tolerance (a slow linear rate would otherwise make adaptive stepping
//    shrink the steps);
//  - the previous solve failed (the step is retried from a restored state);
//  - the tangent's sparsity pattern changed (contact pairs appeared or went);
//  - the path method needs the current tangent (PathMethod::needs_current_tangent: the
//    inertia for the determinant predictor of arc length);
//  - refactor_each_step and this is a step's first iteration;
// asks for a new one, which is then made from the tangent at the current iterate.
#include <cstdint>
#include <string>

#include <tendril/run.hpp>

#include "path_method.hpp"

namespace tendril::statics {

struct NewtonOptions {
  int max_iterations = 20;
  double tolerance = 1e-8;            // relative residual (0: not tested)
  double increment_tolerance = 0.0;   // relative correction (0: not tested)
  bool line_search = true;
  bool rate_by_difference = false;  // dR/dt by a finite difference in t (see settings.hpp)
  bool reuse_tangent = false;       // modified Newton with automatic refresh (above)
  double reuse_contraction = 0.25;  // refactorize when |R_k| > this * |R_k-1|
  bool refactor_each_step = false;  // with reuse: a new factorization at every step's start
  int reuse_iterations = 5;         // with reuse: a new factorization after this many in a step
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double residual_norm = 0.0;
  std::string failure;  // why it did not converge
};

class Newton {
 public:
  Newton(Run& run, NewtonOptions options) : run_(run), sys_(run.system()), opt_(options) {}

  // Solves the step described by `step` (whose h is set) from the current, converged state.
  // On failure the state is left where Newton stopped; the caller restores it.
  NewtonResult solve(PathMethod& method, StepProgress& step);

  // Whether the next solve() may use the line search (newton.cpp); the integrator turns it on
  // only to retry a step that full Newton steps did not solve.
  void set_line_search(bool on) { line_search_ = on; }

  // Residual test at the current (evaluated) state: relative to the force scale, or below the
  // round-off floor once the step has made an iteration.
  bool residual_small(double* residual_norm, int iteration) const;
  // K⁻¹ dR/dt at the current state (evaluates the tangent); empty if it cannot be formed.
  std::vector<double> load_direction();
  // dR/dt at the current, evaluated state. The finite difference leaves the tangent and the
  // time as they were, but the assembled force belongs to t + δ until the next evaluation.
  std::vector<double> load_rate();

 private:
  NewtonResult iterate(PathMethod& method, StepProgress& step);
  // Factorizes the current tangent; false with a reason when even LDLᵀ breaks down.
  bool factorize(int& negative_pivots, std::string& why);
  // Assembles force and, unless a kept factorization will be used, the tangent.
  void evaluate(bool tangent);
  // Moves the state by alpha·(δq, δt) from `base` and evaluates; the residual norm (or +inf).
  double trial(const StepProgress& step, const std::vector<double>& dq, double dt, double alpha);
  // After the full step (residual norm r, evaluated): the step length to take, with the state
  // left at it and r its residual norm (see newton.cpp).
  double line_search(const StepProgress& step, const std::vector<double>& dq, double dt, const std::vector<double>& R0,
                     double r0, const System::Configuration& base, double& r);

  Run& run_;
  System& sys_;
  NewtonOptions opt_;
  // The factorization the solver holds: whether it may be reused, of which pattern, and its
  // inertia; and whether the assembled tangent belongs to the current state.
  bool line_search_ = false;
  bool factor_valid_ = false;
  int definite_in_a_row_ = 0;  // LDL^T factorizations without a negative pivot, in a row
  bool back_to_cholesky_ = false;
  std::uint64_t factor_pattern_ = 0;
  int factor_negative_pivots_ = 0;
  bool tangent_current_ = false;
  bool rigid_motions_checked_ = false;  // before the run's first factorization (rigid_modes.hpp)
};

}  // namespace tendril::statics
