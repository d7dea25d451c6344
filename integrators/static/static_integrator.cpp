#include "static_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include <tendril/error.hpp>
#include <tendril/format.hpp>
#include <tendril/step_transaction.hpp>

#include "control_dof.hpp"
#include "newton.hpp"
#include "path_methods.hpp"
#include "vector_ops.hpp"

namespace tendril::statics {
namespace {

// Step sizes of one run in the method's measure (Δt, Δu or Δs): the current size, its
// bounds, growth after easy steps and halving after failed ones.
struct StepSize {
  double h = 0.0, nominal = 0.0, min = 0.0, max = 0.0;
  bool adaptive = true;
  int desired_iterations = 5;

  void after_success(int iterations) {
    const double sign = h < 0 ? -1.0 : 1.0;
    double a = std::abs(h);
    if (adaptive) {
      // Crisfield's rule: scale with sqrt(desired / actual iterations), within [1/2, 2].
      const double f = std::sqrt(double(desired_iterations) / std::max(iterations, 1));
      a = std::min(a * std::clamp(f, 0.5, 2.0), max);
      if (!std::isfinite(a)) a = std::abs(h);  // growth never makes a finite increment infinite
    } else {
      a = std::min(2.0 * a, std::abs(nominal));  // recover the fixed size after a cut
    }
    h = sign * a;
  }
};

// One step as a transaction: Newton from the committed state, redone with a wider contact
// search if its solution left the search's skin; accepted if it converged, else rejected
// (the state restored exactly). Full Newton steps first: a line search on every iteration
// slows Newton down where full steps converge (a stiff beam's first iterate overshoots in
// axial strain, and the next one corrects it). Only when that attempt fails is the same step
// tried again with the line search (line_search: true), before the caller cuts the increment.
NewtonResult attempt_step(Run& run, Newton& newton, PathMethod& method, StepProgress& step, bool line_search) {
  StepTransaction transaction(run);
  newton.set_line_search(line_search);
  NewtonResult r;
  do r = newton.solve(method, step);
  while (r.converged && transaction.restart_if_outside_skin());
  if (transaction.failed()) {
    r.converged = false;
    r.failure = "the solution kept leaving the contact search's skin";
  }
  if (r.converged) if (auto why = transaction.inadmissible()) r.converged = false, r.failure = *why;
  if (r.converged) transaction.accept();
  else transaction.reject();
  return r;
}

// With tangent: reuse the direction comes from an older factorization, not the exact Newton
// direction, and the line search runs on every iteration of the first attempt too.
NewtonResult solve_step(Run& run, Newton& newton, PathMethod& method, StepProgress& step, bool line_search,
                        bool reuse_tangent) {
  const StepProgress start = step;
  NewtonResult r = attempt_step(run, newton, method, step, line_search && reuse_tangent);
  if (r.converged || !line_search || reuse_tangent) return r;
  step = start;
  const std::string first_failure = r.failure;
  r = attempt_step(run, newton, method, step, true);
  if (!r.converged) r.failure = first_failure + "; with a line search: " + r.failure;
  return r;
}

}  // namespace

void StaticIntegrator::run(Run& run) {
  System& sys = run.system();
  Model& model = sys.model();
  RunStats& stats = run.stats();
  NewtonOptions options;
  options.max_iterations = s_.max_iterations;
  options.tolerance = s_.tolerance;
  options.increment_tolerance = s_.increment_tolerance;
  options.line_search = s_.line_search;
  options.rate_by_difference = s_.rate_by_difference;
  options.reuse_tangent = s_.reuse_tangent;
  options.reuse_contraction = s_.reuse_contraction;
  options.refactor_each_step = s_.refactor_each_step;
  options.reuse_iterations = s_.desired_iterations;
  Newton newton(run, options);

  std::optional<ControlDof> control;
  if (s_.control.given()) control = resolve_control(s_.control, model);

  // --- the initial state: equilibrium at t0 (loads F·f(t0) may be nonzero) ---
  const double t0 = model.state().t;
  sys.set_time(t0);
  if (s_.method != Method::Load && !s_.rate_by_difference && !(norm(sys.external_force_rate()) > 0.0))
    throw Error(std::string("static: method ") + (s_.method == Method::ArcLength ? "arc_length" : "displacement") +
                " needs loads that depend on t (give the loads a scale such as {type: linear, slope: 1})");
  LoadControl load;
  int initial_iterations = 0;
  {
    StepProgress initial{t0, 0.0, 0.0, {}};
    const NewtonResult r = solve_step(run, newton, load, initial, s_.line_search, s_.reuse_tangent);
    if (!r.converged) {
      stats.stop_reason = "no equilibrium at the initial time";
      throw Error("static: no equilibrium at the initial time t = " + format_number(t0) + ": " + r.failure);
    }
    initial_iterations = r.iterations;
  }

  // --- the method and its first increment ---
  std::unique_ptr<PathMethod> method;
  StepSize size;
  size.adaptive = s_.adaptive;
  size.desired_iterations = s_.desired_iterations;
  const double span = s_.t_end > t0 ? s_.t_end - t0 : 1.0;
  switch (s_.method) {
    case Method::Load:
      method = std::make_unique<LoadControl>();
      size.h = s_.increment ? *s_.increment : span / s_.steps;
      break;
    case Method::Displacement:
      method = std::make_unique<DisplacementControl>(*control);
      size.h = s_.increment ? *s_.increment
                            : (*s_.stop_displacement - control->displacement(model)) / s_.steps;
      if (size.h == 0.0) throw Error("static: the control DOF is already at stop.displacement");
      break;
    case Method::ArcLength: {
      // ψ weighs the load factor like a displacement; by default the initial tangent
      // displacement per unit t, so both parts of the first arc are comparable.
      const std::vector<double> v = newton.load_direction();
      const double v_norm = norm(v);
      sys.evaluate(true);  // the rate's finite difference left the force at t + δ
      if (v.empty() || !(v_norm > 0.0))
        throw Error("static: arc_length cannot start: the initial tangent is singular or dR/dt is zero "
                    "(nothing depends on t)");
      const double psi = !s_.arc_spherical ? 0.0 : s_.arc_load_scale ? *s_.arc_load_scale : v_norm;
      method = std::make_unique<ArcLength>(psi, s_.predictor);
      size.h = s_.arc_initial ? *s_.arc_initial : (span / s_.steps) * std::sqrt(v_norm * v_norm + psi * psi);
      run.log("static: arc length " + format_number(size.h) + ", load scale psi " + format_number(psi));
      break;
    }
  }
  // A non-finite increment (an arc length from a tangent displacement that overflowed) would be
  // halved forever: inf / 2 is inf, and NaN passes no bound.
  if (!std::isfinite(size.h)) {
    stats.stop_reason = "increment not finite";
    throw Error("static (" + std::string(method->name()) + "): the first increment is " + format_number(size.h) +
                " (not finite): the loads are too large for the stiffness, or arc_length.initial / increment overflow");
  }
  size.nominal = size.h;
  size.min = s_.min_increment ? *s_.min_increment : 1e-6 * std::abs(size.h);
  size.max = s_.max_increment ? *s_.max_increment : 10.0 * std::abs(size.h);
  if (!s_.adaptive) size.max = std::abs(size.h);

  // --- stop conditions ---
  const double t_eps = 1e-12 * std::max(1.0, std::abs(s_.t_end));
  const double u0 = control ? control->displacement(model) : 0.0;
  const double u_sign = s_.stop_displacement ? (*s_.stop_displacement >= u0 ? 1.0 : -1.0) : 0.0;
  auto remaining_u = [&] { return u_sign * (*s_.stop_displacement - control->displacement(model)); };
  auto t_reached = [&] { return model.state().t >= s_.t_end - t_eps; };
  auto u_reached = [&] {
    return s_.stop_displacement && remaining_u() <= 1e-12 * std::max(std::abs(*s_.stop_displacement), 1e-300);
  };
  // An arc-length path driven by growth that runs back below its start has lost its branch
  // (e.g. where self-contact switches on along the arc): it would trace shorter and shorter
  // filaments until it failed somewhere meaningless, so it stops where it turns below t_min.
  const std::optional<double> t_min =
      s_.method != Method::ArcLength ? std::nullopt : s_.arc_t_min ? s_.arc_t_min
                                     : s_.rate_by_difference ? std::optional<double>(t0) : std::nullopt;
  int accepted = 0;
  double t_peak = t0;  // the largest t accepted so far, for the message
  auto progress = [&] {
    double p = double(accepted) / s_.max_steps;
    p = std::max(p, (model.state().t - t0) / span);
    if (s_.stop_displacement && *s_.stop_displacement != u0)
      p = std::max(p, (control->displacement(model) - u0) / (*s_.stop_displacement - u0));
    return std::clamp(p, 0.0, 1.0);
  };

  StepInfo info;
  info.time = info.load_factor = model.state().t;
  info.residual_norm = norm(sys.residual());
  info.newton_iterations = initial_iterations;
  info.final = t_reached() || u_reached();
  if (info.final) stats.stop_reason = t_reached() ? "t_end reached" : "stop.displacement reached";
  run.step_accepted(info);

  // --- the path ---
  std::string last_failure;
  while (!info.final) {
    if (run.stop_requested()) {
      stats.stop_reason = "stopped on request";
      return;
    }
    // Do not step past the targets of the run.
    double h = size.h;
    if (s_.method == Method::Load) h = std::min(h, s_.t_end - model.state().t);
    if (s_.method == Method::Displacement && s_.stop_displacement)
      h = (h < 0 ? -1.0 : 1.0) * std::min(std::abs(h), remaining_u());

    StepProgress step{model.state().t, h, 0.0, {}};
    const NewtonResult r = solve_step(run, newton, *method, step, s_.line_search, s_.reuse_tangent);
    if (!r.converged) {
      ++stats.rejected_steps;
      last_failure = r.failure;
      size.h = 0.5 * h;  // half of what was tried (h may have been clipped to a target)
      run.log("static: step " + std::to_string(accepted + 1) + " (" + method->name() + ", increment " +
              format_number(h) + ") rejected: " + r.failure + "; retrying with " + format_number(size.h));
      if (!std::isfinite(size.h)) {
        stats.stop_reason = "increment not finite";
        throw Error("static (" + std::string(method->name()) + "): the increment became " + format_number(size.h) +
                    " (not finite) at t = " + format_number(model.state().t) + " after " + std::to_string(accepted) +
                    " accepted steps; last failure: " + last_failure);
      }
      if (!(std::abs(size.h) >= size.min)) {
        stats.stop_reason = "increment below min_increment";
        throw Error("static (" + std::string(method->name()) + "): the increment fell below min_increment " +
                    format_number(size.min) + " at t = " + format_number(model.state().t) + " after " + std::to_string(accepted) +
                    " accepted steps; last failure: " + last_failure +
                    (s_.method == Method::Load ? " (a load limit point? use method: displacement or arc_length)" : ""));
      }
      continue;
    }
    if (t_min && model.state().t < *t_min - t_eps) {
      stats.stop_reason = "path turned back below t_min";
      throw Error("static (arc_length): the path turned back below " +
                  std::string(s_.arc_t_min ? "arc_length.t_min " : "its start t = ") + format_number(*t_min) +
                  ": step " + std::to_string(accepted + 1) + " reached t = " + format_number(model.state().t) +
                  " after the path had reached t = " + format_number(t_peak) +
                  ". A growth-driven path that runs backwards past its start has left the equilibrium "
                  "branch (seen where self-contact switches on along an arc); follow it with method: load "
                  "or the newmark integrator, or set arc_length.t_min to allow it");
    }
    t_peak = std::max(t_peak, model.state().t);
    method->accepted(step);
    ++accepted;
    // Between steps: a body growing by injection inserts its elements; the next step works on
    // the new layout, and observers see it (the state evaluated on it).
    if (sys.remesh()) {
      method->layout_changed(model.num_equations());
      sys.evaluate(false);
    }

    info.step = accepted;
    info.time = info.load_factor = model.state().t;
    info.dt = step.dt;
    info.newton_iterations = r.iterations;
    info.residual_norm = r.residual_norm;
    const char* stop = t_reached() ? "t_end reached"
                       : u_reached() ? "stop.displacement reached"
                       : accepted >= s_.max_steps ? "max_steps reached"
                                                  : nullptr;
    info.final = stop != nullptr;
    if (stop) stats.stop_reason = stop;
    run.set_progress(info.final ? 1.0 : progress());  // before: the progress line and file show this step
    run.step_accepted(info);
    size.after_success(r.iterations);
  }
}

}  // namespace tendril::statics
