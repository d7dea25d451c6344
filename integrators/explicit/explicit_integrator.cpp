#include "explicit_integrator.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <tendril/error.hpp>
#include <tendril/format.hpp>
#include <tendril/step_transaction.hpp>

#include "checkpoint.hpp"
#include "dynamics_run.hpp"
#include "inertia.hpp"
#include "rotation.hpp"

namespace tendril::explicit_dynamics {


Schema explicit_schema() {
  Schema s;
  dynamics::add_common_schema(s);
  s.real("safety", "-", "fraction of the estimated stable step 2/omega_max actually taken").defaults(0.8).positive().at_most(1.0);
  s.integer("estimate_every", "re-estimate the stable step every N steps (0: only at the start)")
      .defaults(std::int64_t(100))
      .non_negative();
  return s;
}

ExplicitSettings read_settings(const Params& p) {
  ExplicitSettings s;
  s.common = dynamics::read_common(p);
  s.safety = p.real("safety");
  s.estimate_every = int(p.integer("estimate_every"));
  if (s.common.damping.stiffness > 0)
    throw InputError(p.where("damping.stiffness"), "the explicit scheme supports mass-proportional damping only "
                                                   "(damping.mass or damping.ratio)");
  return s;
}

namespace {

// Lumped inertia of the free equations: row-sum translational masses, and per node with free
// rotations the material inertia J.
struct Lumped {
  std::vector<double> mass;  // per free equation (0 on rotational equations)
  struct Rot {
    int node, dof0, eq[3];
    Eigen::Matrix3d J, Jinv;
  };
  std::vector<Rot> rot;
};

Lumped lump(const Model& model, const dynamics::Inertia& inertia) {
  Lumped l;
  l.mass = inertia.lumped_translational(model.num_equations());
  for (int e = 0; e < model.num_equations(); ++e) {
    const int d = model.equation_dof(e), node = model.dof_node(d);
    if (d - model.node_first_dof(node) < 3 && !(l.mass[e] > 0))
      throw Error("explicit: node " + std::to_string(node) + " has a free translation without mass; the explicit "
                  "scheme needs a positive lumped mass on every free DOF");
  }
  std::vector<int> inertia_of(model.num_nodes(), -1);
  for (std::size_t i = 0; i < inertia.rotational_nodes().size(); ++i) inertia_of[inertia.rotational_nodes()[i].node] = int(i);
  for (int n = 0; n < model.num_nodes(); ++n) {
    if (model.node_dofs(n) != 6) continue;
    Lumped::Rot r;
    r.node = n;
    r.dof0 = model.node_first_dof(n) + 3;
    int free = 0;
    for (int k = 0; k < 3; ++k) free += (r.eq[k] = model.equation(r.dof0 + k)) >= 0;
    if (free == 0) continue;
    if (free != 3)
      throw Error("explicit: node " + std::to_string(n) + " has partly constrained rotations, which the explicit "
                  "rotation update does not handle; use newmark");
    if (inertia_of[n] < 0 || !(inertia.rotational_nodes()[inertia_of[n]].J.determinant() > 0))
      throw Error("explicit: node " + std::to_string(n) + " has free rotations without rotary inertia");
    r.J = inertia.rotational_nodes()[inertia_of[n]].J;
    r.Jinv = r.J.inverse();
    l.rot.push_back(r);
  }
  return l;
}

Eigen::Vector3d vec(const double* p) { return {p[0], p[1], p[2]}; }

class Explicit {
 public:
  Explicit(Run& run, const ExplicitSettings& s) : run_(run), sys_(run.system()), model_(sys_.model()), s_(s) {}

  void assemble_inertia() {
    inertia_.assemble(sys_);
    lumped_ = lump(model_, inertia_);
  }

  // Largest omega of M^-1 K at the current state by power iteration (tangent evaluated here).
  double omega_max() {
    sys_.evaluate(true);
    const int n = model_.num_equations();
    const SparseMatrix& K = sys_.tangent();
    std::vector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) x[i] = 1.0 + 0.5 * std::sin(3.0 * i + 1.0);
    double lambda = 0;
    for (int it = 0; it < 200; ++it) {
      K.multiply(x.data(), y.data());
      apply_inverse_mass(y);
      double s = 0;
      for (double v : y) s = std::max(s, std::abs(v));
      if (!(s > 0)) return 0.0;
      const double previous = lambda;
      // Rayleigh quotient x.K x / x.M x on the iterate.
      std::vector<double> Kx(n), Mx = y;
      for (int i = 0; i < n; ++i) x[i] = y[i] / s;
      K.multiply(x.data(), Kx.data());
      Mx = x;
      apply_mass(Mx);
      double xKx = 0, xMx = 0;
      for (int i = 0; i < n; ++i) xKx += x[i] * Kx[i], xMx += x[i] * Mx[i];
      lambda = xKx / xMx;
      if (it > 20 && std::abs(lambda - previous) <= 1e-6 * std::abs(lambda)) break;
    }
    return std::sqrt(std::max(lambda, 0.0));
  }

  // a (and angular accelerations) at the current, evaluated state from predicted velocities.
  void accelerations(double h, double c) {
    State& st = model_.state();
    const std::vector<double> r = sys_.residual();
    for (int e = 0; e < model_.num_equations(); ++e) {
      const int d = model_.equation_dof(e);
      if (lumped_.mass[e] > 0) {
        const double v_pred = st.v[d];
        st.a[d] = (r[e] / lumped_.mass[e] - c * v_pred) / (1.0 + 0.5 * c * h);
        st.v[d] = v_pred + 0.5 * h * st.a[d];
      }
    }
    for (const auto& rn : lumped_.rot) {
      const Eigen::Matrix3d R = dynamics::rotation_matrix(st.q.data() + 4 * rn.node);
      const Eigen::Vector3d T = R.transpose() * Eigen::Vector3d(r[rn.eq[0]], r[rn.eq[1]], r[rn.eq[2]]);
      const Eigen::Vector3d W_pred = R.transpose() * vec(st.v.data() + rn.dof0);  // stored spatially
      Eigen::Vector3d A = Eigen::Vector3d::Zero(), W = W_pred;
      for (int it = 0; it < 50; ++it) {  // J A + W x J W + c J W = T with W = W_pred + h/2 A
        const Eigen::Vector3d A_new = rn.Jinv * (T - W.cross(rn.J * W) - c * (rn.J * W));
        const double change = (A_new - A).norm();
        A = A_new;
        W = W_pred + 0.5 * h * A;
        if (change <= 1e-15 * (A.norm() + 1e-300)) break;
      }
      const Eigen::Vector3d w = R * W, al = R * A;
      for (int k = 0; k < 3; ++k) st.v[rn.dof0 + k] = w[k], st.a[rn.dof0 + k] = al[k];
    }
  }

  double kinetic() const {
    const State& st = model_.state();
    double T = 0;
    for (int e = 0; e < model_.num_equations(); ++e) {
      const double v = st.v[model_.equation_dof(e)];
      T += 0.5 * lumped_.mass[e] * v * v;
    }
    for (const auto& rn : lumped_.rot) {
      const Eigen::Vector3d W = dynamics::rotation_matrix(st.q.data() + 4 * rn.node).transpose() * vec(st.v.data() + rn.dof0);
      T += 0.5 * W.dot(rn.J * W);
    }
    return T;
  }

  // Mass-proportional damping force c M v over the free equations.
  std::vector<double> damping_force(double c) const {
    const State& st = model_.state();
    std::vector<double> f(model_.num_equations(), 0.0);
    if (c <= 0) return f;
    for (int e = 0; e < model_.num_equations(); ++e) f[e] = c * lumped_.mass[e] * st.v[model_.equation_dof(e)];
    for (const auto& rn : lumped_.rot) {
      const Eigen::Matrix3d R = dynamics::rotation_matrix(st.q.data() + 4 * rn.node);
      const Eigen::Vector3d m = c * R * rn.J * R.transpose() * vec(st.v.data() + rn.dof0);
      for (int k = 0; k < 3; ++k) f[rn.eq[k]] += m[k];
    }
    return f;
  }

  // One step of size h; returns the increment of the free DOFs (for the work integrals).
  std::vector<double> step(double h, double c, bool with_tangent) {
    State& st = model_.state();
    const int n = model_.num_equations();
    std::vector<double> dq(n, 0.0);
    for (int e = 0; e < n; ++e) {
      const int d = model_.equation_dof(e);
      if (lumped_.mass[e] > 0) dq[e] = h * st.v[d] + 0.5 * h * h * st.a[d];
    }
    std::vector<Eigen::Vector3d> W_pred;
    for (const auto& rn : lumped_.rot) {
      const Eigen::Matrix3d R0 = dynamics::rotation_matrix(st.q.data() + 4 * rn.node);
      const Eigen::Vector3d W0 = R0.transpose() * vec(st.v.data() + rn.dof0), A0 = R0.transpose() * vec(st.a.data() + rn.dof0);
      const Eigen::Vector3d theta = R0 * (h * W0 + 0.5 * h * h * A0);
      for (int k = 0; k < 3; ++k) dq[rn.eq[k]] = theta[k];
      W_pred.push_back(W0 + 0.5 * h * A0);
    }
    // Predicted velocities v0 + h/2 a0 (rotations: material, stored spatially after the update).
    for (int e = 0; e < n; ++e) {
      const int d = model_.equation_dof(e);
      if (lumped_.mass[e] > 0) st.v[d] += 0.5 * h * st.a[d];
    }
    sys_.set_time(st.t + h);
    st.dt = h;
    sys_.apply_increment(dq);
    for (std::size_t i = 0; i < lumped_.rot.size(); ++i) {
      const auto& rn = lumped_.rot[i];
      const Eigen::Vector3d w = dynamics::rotation_matrix(st.q.data() + 4 * rn.node) * W_pred[i];
      for (int k = 0; k < 3; ++k) st.v[rn.dof0 + k] = w[k];
    }
    try {
      sys_.evaluate(with_tangent);
    } catch (const Error& e) {
      throw Error("explicit: " + std::string(e.what()) + " (unstable: is dt above the stable step?)");
    }
    accelerations(h, c);
    return dq;
  }

  dynamics::Inertia& inertia() { return inertia_; }

 private:
  void apply_inverse_mass(std::vector<double>& y) const {
    for (std::size_t e = 0; e < y.size(); ++e)
      if (lumped_.mass[e] > 0) y[e] /= lumped_.mass[e];
    for (const auto& rn : lumped_.rot) {
      const Eigen::Matrix3d R = dynamics::rotation_matrix(model_.state().q.data() + 4 * rn.node);
      const Eigen::Vector3d z = R * rn.Jinv * R.transpose() * Eigen::Vector3d(y[rn.eq[0]], y[rn.eq[1]], y[rn.eq[2]]);
      for (int k = 0; k < 3; ++k) y[rn.eq[k]] = z[k];
    }
  }
  void apply_mass(std::vector<double>& y) const {
    for (std::size_t e = 0; e < y.size(); ++e)
      if (lumped_.mass[e] > 0) y[e] *= lumped_.mass[e];
    for (const auto& rn : lumped_.rot) {
      const Eigen::Matrix3d R = dynamics::rotation_matrix(model_.state().q.data() + 4 * rn.node);
      const Eigen::Vector3d z = R * rn.J * R.transpose() * Eigen::Vector3d(y[rn.eq[0]], y[rn.eq[1]], y[rn.eq[2]]);
      for (int k = 0; k < 3; ++k) y[rn.eq[k]] = z[k];
    }
  }

  Run& run_;
  System& sys_;
  Model& model_;
  const ExplicitSettings& s_;
  dynamics::Inertia inertia_;
  Lumped lumped_;
};

}  // namespace

void ExplicitIntegrator::run(Run& run) {
  System& sys = run.system();
  Model& model = sys.model();
  const dynamics::CommonSettings& c = s_.common;
  dynamics::refuse_ties(model, "explicit");
  // Its lumped inertia and step are set up once for the model's layout.
  if (model.may_remesh())
    throw Error("explicit: a body inserts elements as it grows (growth by injection); use the newmark or static integrator");
  Explicit ex(run, s_);
  int accepted = 0;
  dynamics::Work work;
  double damping = c.damping.mass;
  double h = 0;

  auto stable_step = [&] {
    const double w = ex.omega_max();
    const double hs = w > 0 ? s_.safety * 2.0 / w : (c.dt_max ? *c.dt_max : c.t_end);
    return c.dt_max ? std::min(hs, *c.dt_max) : hs;
  };

  if (!c.resume_from.empty()) {
    const dynamics::Resumed r = dynamics::resume_from_checkpoint(c.resume_from, "explicit", sys);
    h = r.h_next;
    accepted = r.steps;
    work.external = r.work_external;
    work.damping = r.work_damping;
    damping = r.damping_mass;
    sys.evaluate(false);
    ex.assemble_inertia();
  } else {
    dynamics::apply_initial_velocity(model, c.initial);
    sys.set_time(model.state().t);
    sys.evaluate(true);
    ex.assemble_inertia();
    if (c.damping.ratio) {
      const double w1 = c.damping.frequency ? *c.damping.frequency : dynamics::lowest_frequency(run, ex.inertia());
      damping = 2.0 * *c.damping.ratio * w1;
    }
    h = c.dt ? *c.dt : stable_step();
    if (!c.dt) run.log("explicit: estimated stable step " + format_number(h / s_.safety) + " s; using " + format_number(h) + " s");
    sys.evaluate(false);
    ex.accelerations(0.0, damping);
  }

  auto checkpoint = [&] {
    dynamics::Checkpoint cp{"explicit", sys.save(), {}};
    cp.scalars = {{"h_next", h}, {"steps", double(accepted)}, {"work_external", work.external},
                  {"work_damping", work.damping}, {"damping_mass", damping}};
    return cp;
  };
  dynamics::PeriodicCheckpoints periodic(run.output_dir(), c.checkpoint_file, c.write_checkpoint, c.checkpoint_every_steps,
                                         c.checkpoint_every_minutes, c.checkpoint_keep);
  const double dt_min = c.dt_min ? *c.dt_min : 1e-6 * h;  // refused steps are halved down to this
  dynamics::StopRule stop(c);
  const double t0 = model.state().t;
  StepInfo info;
  info.step = accepted;
  info.time = model.state().t;
  info.dt = model.state().dt;  // a resumed run reports its first state as that step was reported
  std::string reason = stop.reason(run, model.state().t, accepted);
  info.final = !reason.empty();
  info.scalars = dynamics::step_scalars(ex.kinetic(), sys.energy(), work, 0.0);
  run.step_accepted(info);

  while (reason.empty()) {
    // Inertia collected at every step (as in newmark): growing bodies gain mass, and a resumed
    // run recomputes exactly what the uninterrupted one used.
    ex.assemble_inertia();
    const bool estimate = !c.dt && s_.estimate_every > 0 && accepted > 0 && accepted % s_.estimate_every == 0;
    if (estimate) h = stable_step();
    // Never past t_end (an estimated stable step may exceed the whole span), and a step that
    // no longer moves the clock (t + h == t: a stable step shrunk below the round-off of t)
    // is a failure, not a loop that runs to max_steps without time passing.
    const double remaining = c.t_end - model.state().t;
    const double h_try = remaining <= 1.1 * h ? remaining : h;
    if (!(h_try > 0.0) || !std::isfinite(h_try) || !(model.state().t + h_try > model.state().t))
      throw Error("explicit: the time step " + format_number(h_try) + " no longer advances the time t = " +
                  format_number(model.state().t) + " (t + dt == t in double precision) after " + std::to_string(accepted) +
                  " steps; the stable step is too small for this time span");
    const std::vector<double> f0 = sys.external_force(), d0 = ex.damping_force(damping);
    StepTransaction transaction(run, h_try);
    std::vector<double> dq = ex.step(h_try, damping, false);
    while (transaction.restart_if_outside_skin()) dq = ex.step(h_try, damping, false);
    if (transaction.failed()) throw Error("explicit: the step at t = " + format_number(model.state().t) + " kept leaving the contact search's skin");
    if (auto why = transaction.inadmissible()) {  // refused (contact too deep, tunnelling): half the step
      transaction.reject();
      ++run.stats().rejected_steps;
      h = 0.5 * h_try;
      run.log("explicit: step at t = " + format_number(model.state().t) + " (dt " + format_number(h_try) + ") refused: " + *why +
              "; retrying with dt " + format_number(h));
      if (h < dt_min) throw Error("explicit: the time step fell below dt_min = " + format_number(dt_min) + " at t = " +
                                  format_number(model.state().t) + "; last refusal: " + *why);
      continue;
    }
    transaction.accept();
    if (c.dt) h = std::min(2.0 * h, *c.dt);  // back to the fixed dt after a refusal
    ++accepted;
    ++run.stats().newton_iterations;  // one force evaluation per step
    const std::vector<double>& f1 = sys.external_force();
    const std::vector<double> d1 = ex.damping_force(damping);
    for (std::size_t e = 0; e < dq.size(); ++e) {
      work.external += dq[e] * 0.5 * (f0[e] + f1[e]);
      work.damping += dq[e] * 0.5 * (d0[e] + d1[e]);
    }
    info.step = accepted;
    info.time = model.state().t;
    info.dt = h_try;
    info.newton_iterations = 0;
    reason = stop.reason(run, model.state().t, accepted);
    info.final = !reason.empty();
    info.scalars = dynamics::step_scalars(ex.kinetic(), sys.energy(), work, 0.0);
    run.set_progress(info.final ? 1.0 : stop.progress(t0, model.state().t, accepted));  // before: the progress line and file show this step
    run.step_accepted(info);
    if (!info.final && periodic.due(accepted)) {
      run.flush_observers();  // the files hold every row up to the checkpoint
      periodic.write(checkpoint(), model, accepted);
    }
  }
  run.stats().stop_reason = reason;
  const double T = ex.kinetic(), U = sys.energy();
  run.log("explicit: " + reason + " at t = " + format_number(model.state().t) + " after " + std::to_string(accepted) +
          " steps; kinetic " + format_number(T) + ", internal " + format_number(U) + ", external work " + format_number(work.external) +
          ", damping work " + format_number(work.damping) + ", balance " + format_number(T + U + work.damping - work.external));
  if (!run.output_dir().empty() && c.write_checkpoint)
    dynamics::write_checkpoint(run.output_dir() + "/" + c.checkpoint_file, checkpoint(), model);
}

}  // namespace tendril::explicit_dynamics
