#pragma once
// A path-following method decides, in every Newton iteration of a step, how much the load
// factor t changes. All three methods share one linearisation: with the residual
// R(q, t) = f_ext(t) - g(q) and its load derivative r = dR/dt = d f_ext/dt, a correction
// (δq, δt) satisfies  K δq = R + δt r,  i.e.  δq = K⁻¹R + δt K⁻¹r  (two solves, one
// factorization). The method supplies δt from its constraint:
//   load control          δt = 0 after t was moved to t_n + Δt;
//   displacement control  δq_c = prescribed change of the control DOF (Batoz & Dhatt 1979);
//   arc length            |Δq|² + ψ²Δt² = Δs² (Crisfield 1981, "A fast incremental/iterative
//                         solution procedure that handles snap-through", Comput. Struct. 13).
#include <vector>

namespace tendril::statics {

// The step being solved: its size in the method's measure (Δt, Δu or Δs) and the increments
// accumulated since the last converged state.
struct StepProgress {
  double t0 = 0.0;
  double h = 0.0;
  double dt = 0.0;
  std::vector<double> dq;
};

// One iteration's linear solves at the current iterate.
struct Linearization {
  int iteration = 0;
  const std::vector<double>& dq_residual;  // K⁻¹ R
  const std::vector<double>& dq_load;      // K⁻¹ r (empty when the method does not need it)
  int negative_pivots = 0;                 // of the factorized K (0 when Cholesky succeeded)
};

class PathMethod {
 public:
  virtual ~PathMethod() = default;
  virtual const char* name() const = 0;
  virtual bool needs_load_direction() const { return true; }
  // Sets up a step of size s.h from the converged state (load control moves t here).
  virtual void begin(StepProgress& s) { (void)s; }
  // The load correction δt of this iteration; false if the constraint cannot be met (the step
  // is then cut back).
  virtual bool load_correction(const StepProgress& s, const Linearization& lin, double& dt) = 0;
  // Whether the constraint of the step holds (the residual test is separate).
  virtual bool constraint_met(const StepProgress& s) const = 0;
  // A backtracking line search may scale this iteration's correction. The first iteration of
  // displacement and arc-length control imposes the step itself, so it is taken whole.
  virtual bool line_search_allowed(int iteration) const { return iteration > 0; }
  // Whether iteration `iteration` needs a factorization of the current tangent even when the
  // Newton iteration keeps an older one (NewtonOptions::reuse_tangent).
  virtual bool needs_current_tangent(int iteration) const { (void)iteration; return false; }
  // A converged step was accepted.
  virtual void accepted(const StepProgress& s) { (void)s; }
  // The model's layout changed after an accepted step (System::remesh): old equations keep
  // their numbers, new ones are appended, `num_equations` in all.
  virtual void layout_changed(int num_equations) { (void)num_equations; }
};

}  // namespace tendril::statics
