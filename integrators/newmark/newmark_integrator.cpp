#include "newmark_integrator.hpp"

#include <algorithm>
#include <cmath>

#include <tendril/error.hpp>
#include <tendril/format.hpp>
#include <tendril/step_transaction.hpp>

#include "checkpoint.hpp"
#include "dynamics_run.hpp"
#include "newmark_step.hpp"
#include "rejection_log.hpp"

namespace tendril::newmark {


void NewmarkIntegrator::run(Run& run) {
  System& sys = run.system();
  Model& model = sys.model();
  RunStats& stats = run.stats();
  const dynamics::CommonSettings& c = s_.common;
  dynamics::refuse_ties(model, "newmark");
  dynamics::Inertia inertia;
  NewmarkStep stepper(run, s_, inertia);
  stepper.length_scale = c.length_scale ? *c.length_scale : dynamics::default_length_scale(model);

  double h = *c.dt;
  const double dt_min = c.dt_min ? *c.dt_min : 1e-6 * h;
  const double dt_max = c.dt_max ? *c.dt_max : (s_.adaptive ? 100.0 * h : h);
  int accepted = 0;
  dynamics::Work work;
  double damping_mass = c.damping.mass;

  // How the last accepted step went: a checkpoint keeps it, so a resumed run reports its first
  // state exactly as the uninterrupted run reported that step (the outputs' rows stay identical).
  int last_iterations = 0;
  double last_residual = 0, last_error = 0;
  // No growth right after a rejected attempt (Hairer & Wanner's rule). A stop request can end a
  // run of rejections, so the checkpoint keeps it: else the resumed run's next step grows where
  // the uninterrupted one's does not.
  bool after_rejection = false;

  // --- the initial state: fresh (initial velocities, a0 from the equation of motion) or resumed ---
  if (!c.resume_from.empty()) {
    const dynamics::Resumed r = dynamics::resume_from_checkpoint(c.resume_from, "newmark", sys);
    h = r.h_next;
    accepted = r.steps;
    work.external = r.work_external;
    work.damping = r.work_damping;
    damping_mass = r.damping_mass;
    if (r.solver_ldlt) sys.solver().set_kind(Factorization::LDLT);
    last_iterations = r.last_iterations, last_residual = r.last_residual, last_error = r.last_error;
    after_rejection = r.after_rejection;
    if (s_.generalized_alpha()) stepper.set_pseudo_acceleration(r.pseudo_acceleration);  // empty: from a
    run.log("newmark: resumed from " + c.resume_from + " at t = " + format_number(model.state().t) + ", step " +
            std::to_string(accepted));
    sys.evaluate(true);
    inertia.assemble(sys);
  } else {
    dynamics::apply_initial_velocity(model, c.initial);
    sys.set_time(model.state().t);
    sys.evaluate(true);
    inertia.assemble(sys);
    if (inertia.empty()) throw Error("newmark: no body has mass (give the elements a density)");
    if (c.damping.ratio) {
      const double w1 = c.damping.frequency ? *c.damping.frequency : dynamics::lowest_frequency(run, inertia);
      damping_mass = 2.0 * *c.damping.ratio * w1;
      run.log("newmark: damping ratio " + format_number(*c.damping.ratio) + " at omega1 = " + format_number(w1) +
              " rad/s: mass-proportional coefficient " + format_number(damping_mass) + " 1/s");
    }
    stepper.set_damping(damping_mass, c.damping.stiffness);
    std::string why;
    if (!stepper.initial_acceleration(why)) run.log("newmark: initial acceleration set to 0: " + why);
  }
  stepper.set_damping(damping_mass, c.damping.stiffness);

  const double t0 = model.state().t;
  dynamics::StopRule stop(c);
  auto energy_row = [&](StepInfo& info, double err) {
    info.scalars = dynamics::step_scalars(dynamics::kinetic_energy(model, inertia), sys.energy(), work, err);
    if (s_.tangent == NewmarkSettings::Tangent::Krylov)  // cumulative, as the summary's factorizations
      info.scalars.emplace_back("gmres_iterations", double(stepper.krylov_iterations_));
  };
  auto checkpoint = [&] {
    dynamics::Checkpoint cp{"newmark", sys.save(), {}, {}};
    // (No pseudo-acceleration before the first step: a resumed run then starts from ah0 = a0, as this one would.)
    if (s_.generalized_alpha() && !stepper.pseudo_acceleration().empty())
      cp.vectors["pseudo_acceleration"] = stepper.pseudo_acceleration();
    cp.scalars = {{"h_next", h}, {"steps", double(accepted)}, {"work_external", work.external},
                  {"work_damping", work.damping}, {"damping_mass", damping_mass},
                  {"solver_ldlt", stepper.next_factorization_ldlt() ? 1.0 : 0.0},
                  {"last_iterations", double(last_iterations)}, {"last_residual", last_residual}, {"last_error", last_error},
                  {"after_rejection", after_rejection ? 1.0 : 0.0}};
    return cp;
  };
  auto write_outputs = [&] {
    if (run.output_dir().empty()) return;
    if (c.write_checkpoint) dynamics::write_checkpoint(run.output_dir() + "/" + c.checkpoint_file, checkpoint(), model);
  };
  dynamics::PeriodicCheckpoints periodic(run.output_dir(), c.checkpoint_file, c.write_checkpoint, c.checkpoint_every_steps,
                                         c.checkpoint_every_minutes, c.checkpoint_keep);

  StepInfo info;
  info.step = accepted;
  info.time = model.state().t;
  info.dt = model.state().dt;
  info.newton_iterations = last_iterations;
  info.residual_norm = last_residual;
  std::string reason = stop.reason(run, model.state().t, accepted);
  info.final = !reason.empty();
  energy_row(info, last_error);
  run.step_accepted(info);

  std::string last_failure;
  dynamics::RejectionLog rejection_log;
  while (reason.empty()) {
    // Stretch a step by up to 10 % rather than leave a sliver before t_end: on a tiny step the
    // accelerations du / (beta h^2) are dominated by the round-off of the positions.
    const double remaining = c.t_end - model.state().t;
    const double h_try = remaining <= 1.1 * h ? remaining : h;
    StepTransaction transaction(run, h_try);
    StepResult r;
    do r = stepper.solve(sys.step_start(), h_try);
    while (r.converged && transaction.restart_if_outside_skin());
    if (transaction.failed()) r.converged = false, r.failure = "the solution kept leaving the contact search's skin";
    if (r.converged) if (auto why = transaction.inadmissible()) r.converged = false, r.failure = *why;
    const bool too_inaccurate = r.converged && s_.adaptive && r.error > 1.0;
    if (!r.converged || too_inaccurate) {
      transaction.reject();
      // newton: reuse: the retry starts from a fresh factorization. newton: krylov keeps it as the
      // preconditioner (GMRES tells when it no longer fits).
      if (s_.tangent != NewmarkSettings::Tangent::Krylov) stepper.forget_factorization();
      ++stats.rejected_steps;
      after_rejection = true;
      last_failure = r.converged ? "local error " + format_number(r.error) + " x tolerance" : r.failure;
      h = r.converged ? h_try * std::clamp(0.9 * std::pow(r.error, -1.0 / 3.0), 0.2, 0.9) : 0.5 * h_try;
      rejection_log.log(run, "newmark: step " + std::to_string(accepted + 1) + " at t = " + format_number(model.state().t) +
                                 " (dt " + format_number(h_try) + ") rejected: " + last_failure + "; retrying with dt " +
                                 format_number(h));
      // A step that no longer advances t, or whose h^2 (the accelerations' denominator)
      // underflows, can only be rejected again: fail instead of retrying forever.
      const double t = model.state().t;
      if (h < dt_min || !(t + h > t) || !(h * h > 0)) {
        stats.stop_reason = "dt below dt_min";
        write_outputs();
        throw Error("newmark: the time step fell to " + format_number(h) +
                    (h < dt_min ? ", below dt_min = " + format_number(dt_min) : std::string(", where t + dt no longer advances t or dt^2 underflows")) +
                    ", at t = " + format_number(t) + " after " + std::to_string(accepted) + " accepted steps; last failure: " + last_failure);
      }
      if (run.stop_requested()) {  // a stop request ends a run of rejections too
        reason = "stopped on request";
        break;
      }
      continue;
    }
    transaction.accept();
    stepper.commit();
    ++accepted;
    const bool was_rejected = after_rejection;
    after_rejection = false;
    work.external += r.work.external;
    work.damping += r.work.damping;
    // Between steps: a body growing by injection inserts its elements (new nodes' velocities
    // and accelerations interpolated by the element); the inertia follows the new layout.
    if (sys.remesh()) {
      sys.evaluate(true);
      stepper.extend_pseudo_acceleration(model.state());
    }
    // At t_n+1, for its energy row and the next step: growing bodies gain mass with their
    // length. (Here rather than at the step's beginning, so a resumed run, which assembles it
    // at its first state, reports that state's kinetic energy as this run does.)
    inertia.assemble(sys);

    // Next step: the error controller (local error ~ h^3) limited by the Newton effort.
    if (s_.adaptive) {
      double f = r.error > 0 ? 0.9 * std::pow(r.error, -1.0 / 3.0) : 2.0;
      if (s_.tangent == NewmarkSettings::Tangent::Krylov) {
        // Inexact Newton: its effort is the factorizations and GMRES products; a step that had
        // to factorize does not grow.
        if (r.factorizations > 0) f = std::min(f, 1.0);
      } else if (s_.tangent != NewmarkSettings::Tangent::Reuse) {
        if (r.iterations > s_.desired_iterations) f = std::min(f, std::sqrt(double(s_.desired_iterations) / r.iterations));
      } else {
        // Modified Newton converges linearly by design: its effort is the factorizations. A
        // step that had to refresh twice does not grow; small growth keeps h (and with it
        // the kept factorization, see NewmarkStep::needs_factorization).
        if (r.factorizations > 1) f = std::min(f, 1.0);
        if (f >= 1.0 && f <= 1.25 && h_try == h) f = 1.0;
      }
      if (was_rejected) f = std::min(f, 1.0);
      h = std::clamp(h_try * std::clamp(f, 0.2, 2.0), dt_min, dt_max);
    } else {
      h = std::min(2.0 * h, *c.dt);  // back to the fixed dt after a cut (not after the clip to t_end)
    }

    info.step = accepted;
    info.time = model.state().t;
    info.dt = h_try;
    info.newton_iterations = last_iterations = r.iterations;
    info.residual_norm = last_residual = r.residual_norm;
    last_error = r.error;
    reason = stop.reason(run, model.state().t, accepted);
    info.final = !reason.empty();
    energy_row(info, r.error);
    run.set_progress(info.final ? 1.0 : stop.progress(t0, model.state().t, accepted));  // before: the progress line and file show this step
    run.step_accepted(info);
    if (!info.final && periodic.due(accepted)) {
      run.flush_observers();  // the files hold every row up to the checkpoint
      periodic.write(checkpoint(), model, accepted);
    }
  }
  stats.stop_reason = reason;
  const double T = dynamics::kinetic_energy(model, inertia), U = sys.energy();
  run.log("newmark: " + reason + " at t = " + format_number(model.state().t) + "; kinetic " + format_number(T) + ", internal " + format_number(U) +
          ", external work " + format_number(work.external) + ", damping work " + format_number(work.damping) + ", balance " +
          format_number(T + U + work.damping - work.external));
  if (stepper.ldlt_switches_ > 0)
    run.log("newmark: the solver switched to LDL^T " + std::to_string(stepper.ldlt_switches_) + " times and back to Cholesky " +
            std::to_string(stepper.cholesky_returns_) + " times");
  if (s_.tangent == NewmarkSettings::Tangent::Krylov)
    run.log("newmark: " + std::to_string(stats.factorizations) + " factorizations, " +
            std::to_string(stepper.krylov_iterations_) + " GMRES iterations preconditioned by them");
  write_outputs();
}

}  // namespace tendril::newmark
