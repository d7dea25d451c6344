#pragma once
// The three path-following methods of the static integrator.
#include "control_dof.hpp"
#include "path_method.hpp"
#include "settings.hpp"

namespace tendril::statics {

// Newton at a fixed load factor: t jumps to t_n + h, then δt = 0. Cannot pass a limit point.
class LoadControl final : public PathMethod {
 public:
  const char* name() const override { return "load"; }
  bool needs_load_direction() const override { return false; }
  void begin(StepProgress& s) override { s.dt = s.h; }
  bool load_correction(const StepProgress&, const Linearization&, double& dt) override {
    dt = 0.0;
    return true;
  }
  bool constraint_met(const StepProgress&) const override { return true; }
  bool line_search_allowed(int) const override { return true; }
};

// The control DOF's displacement grows by h per step; t is the extra unknown. Passes load
// limit points (not displacement limit points, "snap-back").
class DisplacementControl final : public PathMethod {
 public:
  explicit DisplacementControl(ControlDof c) : control_(c) {}
  const char* name() const override { return "displacement"; }
  bool load_correction(const StepProgress& s, const Linearization& lin, double& dt) override;
  bool constraint_met(const StepProgress& s) const override;
  // The first iteration moves along the tangent at the step's start (as arc length).
  bool needs_current_tangent(int iteration) const override { return iteration == 0; }

 private:
  ControlDof control_;
};

// Crisfield's arc length: spherical (ψ > 0) or cylindrical (ψ = 0) constraint on the whole
// step's increment; passes load and displacement limit points.
class ArcLength final : public PathMethod {
 public:
  ArcLength(double psi, PredictorSign rule) : psi_(psi), rule_(rule) {}
  const char* name() const override { return "arc_length"; }
  bool load_correction(const StepProgress& s, const Linearization& lin, double& dt) override;
  bool constraint_met(const StepProgress& s) const override;
  void accepted(const StepProgress& s) override;
  // The previous increment is zero on the new equations (inserted nodes had not moved).
  void layout_changed(int num_equations) override { previous_dq_.resize(num_equations, 0.0); }
  // The predictor follows the tangent at the step's start (and the determinant rule reads
  // its inertia): with an older factorization it is off the path to first order in the step.
  bool needs_current_tangent(int iteration) const override { return iteration == 0; }
  double psi() const { return psi_; }

 private:
  double predictor_sign(const Linearization& lin) const;
  double psi_;
  PredictorSign rule_;
  bool have_previous_ = false;
  std::vector<double> previous_dq_;
  double previous_dt_ = 0.0;
};

}  // namespace tendril::statics
