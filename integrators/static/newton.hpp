#pragma once
// Newton iterations of one static step, shared by every path-following method: assemble,
// factorize (switching to LDLᵀ when the tangent is not positive definite), solve for K⁻¹R and
// K⁻¹r, let the method pick δt, and apply the correction with a backtracking line search on
// the residual norm.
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

  // Residual test at the current (evaluated) state.
  bool residual_small(double* residual_norm = nullptr) const;
  // K⁻¹ dR/dt at the current state (evaluates the tangent); empty if it cannot be formed.
  std::vector<double> load_direction();
  // dR/dt at the current, evaluated state. The finite difference leaves the tangent and the
  // time as they were, but the assembled force belongs to t + δ until the next evaluation.
  std::vector<double> load_rate();

 private:
  // Factorizes the current tangent; false with a reason when even LDLᵀ breaks down.
  bool factorize(int& negative_pivots, std::string& why);
  // Moves the state by alpha·(δq, δt) from `base` and evaluates; the residual norm (or +inf).
  double trial(const StepProgress& step, const std::vector<double>& dq, double dt, double alpha);

  Run& run_;
  System& sys_;
  NewtonOptions opt_;
};

}  // namespace tendril::statics
