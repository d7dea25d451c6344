#include "newmark_step.hpp"

#include "preconditioned_gmres.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tendril/error.hpp>
#include <tendril/format.hpp>

#include "rotation.hpp"

namespace tendril::newmark {
namespace {

double norm(const std::vector<double>& a) {
  double s = 0;
  for (double v : a) s += v * v;
  return std::sqrt(s);
}
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
Eigen::Vector3d vec(const double* p) { return {p[0], p[1], p[2]}; }

}  // namespace

NewmarkStep::NewmarkStep(Run& run, const NewmarkSettings& s, dynamics::Inertia& inertia)
    : run_(run), sys_(run.system()), s_(s), inertia_(inertia) {}

std::vector<double> NewmarkStep::free_values(const std::vector<double>& per_dof) const {
  const Model& m = sys_.model();
  std::vector<double> f(m.num_equations());
  for (int e = 0; e < m.num_equations(); ++e) f[e] = per_dof[m.equation_dof(e)];
  return f;
}

void NewmarkStep::extend_pseudo_acceleration(const State& s) {
  if (!s_.generalized_alpha() || ahat_.empty() || ahat_.size() >= s.a.size()) return;
  const Model& m = sys_.model();
  const std::size_t old_size = ahat_.size();
  ahat_.resize(s.a.size());
  for (std::size_t d = old_size; d < s.a.size(); ++d) ahat_[d] = s.a[d];
  for (int n = 0; n < m.num_nodes(); ++n) {
    if (m.node_dofs(n) != 6 || std::size_t(m.node_first_dof(n)) < old_size) continue;
    const int d0 = m.node_first_dof(n) + 3;
    const Eigen::Vector3d A = dynamics::rotation_matrix(s.q.data() + 4 * n).transpose() * vec(s.a.data() + d0);
    for (int k = 0; k < 3; ++k) ahat_[d0 + k] = A[k];
  }
}

void NewmarkStep::begin(const State& s0, double h) {
  const Model& m = sys_.model();
  s0_ = &s0;
  h_ = h;
  std::vector<int> node_inertia(m.num_nodes(), -1);
  const auto& rn = inertia_.rotational_nodes();
  for (std::size_t i = 0; i < rn.size(); ++i) node_inertia[rn[i].node] = int(i);
  rot_.clear();
  node_rot_.assign(m.num_nodes(), -1);
  const std::vector<double> lumped = inertia_.lumped_translational(m.num_equations());
  if (s_.generalized_alpha() && ahat_.size() != s0.a.size()) {
    // A fresh start: ah0 = a0 (Arnold & Bruls 2007), rotations in the material frame.
    ahat_ = s0.a;
    for (int n = 0; n < m.num_nodes(); ++n) {
      if (m.node_dofs(n) != 6) continue;
      const int d0 = m.node_first_dof(n) + 3;
      const Eigen::Vector3d A = dynamics::rotation_matrix(s0.q.data() + 4 * n).transpose() * vec(s0.a.data() + d0);
      for (int k = 0; k < 3; ++k) ahat_[d0 + k] = A[k];
    }
  }
  ahat1_ = s_.generalized_alpha() ? ahat_ : std::vector<double>();
  for (int n = 0; n < m.num_nodes(); ++n) {
    if (m.node_dofs(n) != 6) continue;
    Rot r;
    r.node = n;
    r.dof0 = m.node_first_dof(n) + 3;
    r.inertia = node_inertia[n];
    r.R0 = dynamics::rotation_matrix(s0.q.data() + 4 * n);
    r.W0 = r.R0.transpose() * vec(s0.v.data() + r.dof0);
    r.A0 = r.R0.transpose() * vec(s0.a.data() + r.dof0);
    r.W = r.W0;
    r.A = r.A0;
    r.Ah0 = s_.generalized_alpha() ? vec(ahat_.data() + r.dof0) : r.A0;
    r.Ah = r.Ah0;
    r.Theta.setZero();
    if (r.inertia >= 0) {
      double mass = 0;
      int free = 0;
      for (int k = 0; k < 3; ++k) {
        const int e = m.equation(m.node_first_dof(n) + k);
        if (e >= 0) mass += lumped[e], ++free;
      }
      if (free && mass > 0) r.J_per_mass = rn[r.inertia].J * (free / mass);
    }
    node_rot_[n] = int(rot_.size());
    rot_.push_back(r);
  }
}

void NewmarkStep::update_kinematics() {
  const Model& m = sys_.model();
  State& st = sys_.model().state();
  const State& s0 = *s0_;
  const double h = h_, b = s_.beta, g = s_.gamma;
  // Generalized-alpha: the Newmark relations give the pseudo-acceleration ah1, the
  // acceleration follows from (1 - am) ah1 + am ah0 = (1 - af) a1 + af a0.
  const bool ga = s_.generalized_alpha();
  const double am = s_.alpha_m, af = s_.alpha_f;
  for (int n = 0; n < m.num_nodes(); ++n) {
    const int f = m.node_first_dof(n);
    for (int k = 0; k < 3; ++k) {
      const int d = f + k;
      const double du = st.x[3 * n + k] - s0.x[3 * n + k];
      const double ah0 = ga ? ahat_[d] : s0.a[d];
      const double ah = (du - h * s0.v[d] - h * h * (0.5 - b) * ah0) / (b * h * h);
      st.a[d] = ga ? ((1 - am) * ah + am * ah0 - af * s0.a[d]) / (1 - af) : ah;
      st.v[d] = s0.v[d] + h * ((1 - g) * ah0 + g * ah);
      if (ga) ahat1_[d] = ah;
    }
  }
  for (Rot& r : rot_) {
    r.Theta = dynamics::material_step_rotation(s0.q.data() + 4 * r.node, st.q.data() + 4 * r.node);
    r.Ah = (r.Theta - h * r.W0 - h * h * (0.5 - b) * r.Ah0) / (b * h * h);
    r.A = ga ? Eigen::Vector3d(((1 - am) * r.Ah + am * r.Ah0 - af * r.A0) / (1 - af)) : r.Ah;
    r.W = r.W0 + h * ((1 - g) * r.Ah0 + g * r.Ah);
    if (ga)
      for (int k = 0; k < 3; ++k) ahat1_[r.dof0 + k] = r.Ah[k];
    const Eigen::Matrix3d R = dynamics::rotation_matrix(st.q.data() + 4 * r.node);
    const Eigen::Vector3d w = R * r.W, al = R * r.A;
    for (int k = 0; k < 3; ++k) st.v[r.dof0 + k] = w[k], st.a[r.dof0 + k] = al[k];
  }
}

void NewmarkStep::damping_force(const std::vector<double>& v_free, bool end_of_step, std::vector<double>& f) const {
  f.assign(v_free.size(), 0.0);
  if (c_mass_ > 0) {
    inertia_.multiply(v_free, f);
    for (double& x : f) x *= c_mass_;
    const Model& m = sys_.model();
    const auto& rn = inertia_.rotational_nodes();
    for (const Rot& r : rot_) {
      if (r.inertia < 0) continue;
      const Eigen::Matrix3d R = end_of_step ? dynamics::rotation_matrix(m.state().q.data() + 4 * r.node) : r.R0;
      const Eigen::Vector3d mom = c_mass_ * R * (rn[r.inertia].J * (end_of_step ? r.W : r.W0));
      for (int k = 0; k < 3; ++k)
        if (rn[r.inertia].eq[k] >= 0) f[rn[r.inertia].eq[k]] += mom[k];
    }
  }
  if (c_stiff_ > 0 && CK_.n == int(v_free.size())) {
    std::vector<double> Kv(v_free.size());
    CK_.multiply(v_free.data(), Kv.data());
    for (std::size_t i = 0; i < f.size(); ++i) f[i] += c_stiff_ * Kv[i];
  }
}

void NewmarkStep::residual(std::vector<double>& r, double& scale) {
  const Model& m = sys_.model();
  r = sys_.residual();
  const std::vector<double> a = free_values(m.state().a), v = free_values(m.state().v);
  std::vector<double> Ma, fd;
  inertia_.multiply(a, Ma);
  damping_force(v, true, fd);
  const auto& rn = inertia_.rotational_nodes();
  for (const Rot& rt : rot_) {
    if (rt.inertia < 0) continue;
    const Eigen::Matrix3d& J = rn[rt.inertia].J;
    const Eigen::Matrix3d R = dynamics::rotation_matrix(m.state().q.data() + 4 * rt.node);
    const Eigen::Vector3d mom = R * (J * rt.A + rt.W.cross(J * rt.W));
    for (int k = 0; k < 3; ++k)
      if (rn[rt.inertia].eq[k] >= 0) Ma[rn[rt.inertia].eq[k]] += mom[k];
  }
  for (std::size_t i = 0; i < r.size(); ++i) r[i] -= Ma[i] + fd[i];
  scale = std::max({norm(sys_.external_force()), norm(sys_.internal_force_all_dofs()), norm(Ma)});
}

void NewmarkStep::build_effective(SparseMatrix& S) {
  ScopedTimer timer(sys_.timers(), "assembly");  // the matrix the iteration solves is assembled work
  const SparseMatrix& K = sys_.tangent();
  if (S.pattern_id != K.pattern_id) S = K;
  S.value = K.value;
  const double h = h_, b = s_.beta, g = s_.gamma;
  if (c_stiff_ > 0) {
    if (CK_.pattern_id != K.pattern_id) CK_ = K;  // the pattern changed within the step
    for (std::size_t i = 0; i < S.value.size(); ++i) S.value[i] += c_stiff_ * g / (b * h) * CK_.value[i];
  }
  // Inertia and mass-proportional damping: d a / d u = 1/(beta h^2), d v / d u = gamma/(beta h).
  // Generalized-alpha: d a / d u = (1 - alpha_m) / ((1 - alpha_f) beta h^2).
  const double cm = (1 - s_.alpha_m) / ((1 - s_.alpha_f) * b * h * h) + c_mass_ * g / (b * h);
  inertia_.add_translational(S, cm);
  if (S.full()) {
    add_exact_rotational_inertia(S, cm);
  } else {
    // A symmetric pattern takes the symmetric leading part of the rotations' linearization;
    // the gyroscopic and dexp terms (O(h |Omega|) relative to it, mostly skew) are left to
    // the Newton iterations, which then converge linearly.
    inertia_.add_rotational(S, sys_.model(), cm);
  }
}

bool NewmarkStep::factorize(std::string& why) {
  const SparseMatrix& K = sys_.tangent();
  SparseMatrix& S = sys_.scratch_matrix();
  build_effective(S);
  const double h = h_;
  if (definite_again_) {
    // LDL^T is simplicial, column by column; the supernodal LL^T is several times faster on a
    // sheet. Indefinite moments (a snap, deep contact) pass, so the solver goes back to it.
    definite_again_ = false;
    sys_.solver().set_kind(Factorization::Cholesky);
    if (++cholesky_returns_ <= 3)
      run_.log("newmark: effective tangent definite again; back to the Cholesky factorization" +
               std::string(cholesky_returns_ == 3 ? " (further switches are counted at the end)" : ""));
  }
  FactorResult f = sys_.factorize(S);
  ++run_.stats().factorizations;
  factor_valid_ = f.ok, factor_pattern_ = K.pattern_id, factor_h_ = h, factor_n_ = S.n;
  if (!f.ok && s_.indefinite_ldlt && sys_.solver().kind() == Factorization::Cholesky) {
    // Geometric stiffness (compression, non-equilibrium moments in the rotation chart) can
    // outweigh the inertia at large steps; Newton does not need a definite matrix. Continue
    // with LDL^T while the tangent stays indefinite.
    if (++ldlt_switches_ <= 3)
      run_.log("newmark: effective tangent not positive definite (column " + std::to_string(f.failed_column) +
               "); switching the solver to LDL^T" + (ldlt_switches_ == 3 ? " (further switches are counted at the end)" : ""));
    sys_.solver().set_kind(Factorization::LDLT);
    f = sys_.factorize(S);
    ++run_.stats().factorizations;
    factor_valid_ = f.ok;
  }
  // No negative pivot: the tangent is positive definite (Sylvester), so the next factorization
  // may be LL^T again. (Not now: this factor is the one the solves use. The static path waits
  // for three in a row, as its arc-length predictor reads the inertia; here a failed attempt
  // costs one partial factorization.)
  if (f.ok && s_.indefinite_ldlt && sys_.solver().kind() == Factorization::LDLT && f.negative_pivots == 0)
    definite_again_ = true;
  if (!f.ok) why = "effective tangent not positive definite (column " + std::to_string(f.failed_column) + "): " + f.message;
  return f.ok;
}

void NewmarkStep::add_exact_rotational_inertia(SparseMatrix& S, double cm) const {
  // The moment m = R (J A + Omega x J Omega) + a0_R R J Omega under a spatial increment e,
  // R <- exp(e^) R: d(R v) = -[m]x e + R dv, and Theta = log(R0^T R) moves by
  // dTheta = T^-1(Theta) R^T e, so dA = dTheta/(beta h^2) and dOmega = gamma/(beta h) dTheta:
  //   dm/de = -[m]x + R (cm J + gamma/(beta h) ([Omega]x J - [J Omega]x)) T^-1(Theta) R^T.
  const double h = h_, b = s_.beta, g = s_.gamma;
  const auto& rn = inertia_.rotational_nodes();
  const State& st = sys_.model().state();
  for (const Rot& rt : rot_) {
    if (rt.inertia < 0) continue;
    const Eigen::Matrix3d& J = rn[rt.inertia].J;
    const Eigen::Matrix3d R = dynamics::rotation_matrix(st.q.data() + 4 * rt.node);
    const Eigen::Vector3d JW = J * rt.W;
    const Eigen::Vector3d m = R * (J * rt.A + rt.W.cross(JW) + c_mass_ * JW);
    const Eigen::Matrix3d D = cm * J + g / (b * h) * (dynamics::skew(rt.W) * J - dynamics::skew(JW));
    const Eigen::Matrix3d B = -dynamics::skew(m) + R * D * dynamics::dexp_inverse(rt.Theta) * R.transpose();
    dynamics::Inertia::add_rotational_block(S, rn[rt.inertia], B);
  }
}

double NewmarkStep::rotation_error2(const Rot& r, const Eigen::Vector3d& dTheta) const {
  if (s_.rotation_error == NewmarkSettings::RotationError::Radians || r.J_per_mass.isZero()) return dTheta.squaredNorm();
  return dTheta.dot(r.J_per_mass * dTheta) / (length_scale * length_scale);
}

double NewmarkStep::roundoff_floor() const {
  const Model& m = sys_.model();
  double x2 = 0;
  for (int e = 0; e < m.num_equations(); ++e) {
    const int d = m.equation_dof(e);
    const int node = m.dof_node(d), local = d - m.node_first_dof(node);
    const double x = local < 3 ? m.state().x[3 * node + local] : 1.0;  // rotations: O(1) rad
    x2 += x * x;
  }
  return 1e3 * std::numeric_limits<double>::epsilon() * std::sqrt(x2);
}

// Each equation's force is computed from coordinates rounded to ulp(|x|) of their node, so it
// rounds by about its stiffness times that: K_ee eps |x| (a rotation's chart rounds at eps rad).
// The filament's axial stiffness dominates: 2 EA / L eps |x| is 2e-10 N a node for 4000
// elements on the paper's sigma = 30 ring, a norm of ~1e-8 N, where 100 x the tolerance of a
// 1e-5 N force scale is 1e-11 N (docs/dynamics.md).
double NewmarkStep::residual_floor() const {
  const SparseMatrix& K = sys_.tangent();
  const Model& m = sys_.model();
  if (K.n != m.num_equations() || K.value.size() != K.row.size()) return 0.0;
  const double* x = m.state().x.data();
  double f2 = 0;
  for (int e = 0; e < K.n; ++e) {
    const int at = K.find(e, e);
    if (at < 0) continue;
    const int d = m.equation_dof(e);
    const int node = m.dof_node(d);
    const double* p = x + 3 * node;
    const double size = d - m.node_first_dof(node) < 3 ? std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}) : 1.0;
    const double f = std::abs(K.value[at]) * std::numeric_limits<double>::epsilon() * size;
    f2 += f * f;
  }
  return std::sqrt(f2);
}

// newton: krylov keeps the factorization as a preconditioner: every iteration assembles the
// effective tangent and solves it by GMRES preconditioned with the kept factorization (made at
// an earlier iterate, step size or contact set). Only when GMRES does not reach
// krylov.tolerance in krylov.max_iterations (the tangent has drifted too far from the kept one),
// or there is no factorization of this many equations, is the tangent factorized anew.
bool NewmarkStep::krylov_solve(const std::vector<double>& r, std::vector<double>& d) {
  const int n = int(r.size());
  if (!factor_valid_ || factor_n_ != n) return false;
  build_effective(effective_);
  const GmresResult g = preconditioned_gmres(
      n,
      [&](const double* x, double* y) {
        ScopedTimer timer(sys_.timers(), "krylov");  // GMRES's products; its substitutions are "solve"
        effective_.multiply(x, y);
      },
      [&](const double* x, double* y) { sys_.apply_inverse(x, y); }, r, d, s_.krylov_tolerance,
      s_.krylov_max_iterations);
  krylov_iterations_ += g.iterations;
  if (s_.log_newton)
    run_.log("newmark: GMRES " + std::to_string(g.iterations) + " iterations, relative residual " +
             format_number(g.relative_residual) + (g.converged ? "" : " (not converged: factorizing)"));
  return g.converged;
}

// newton: reuse is modified Newton with automatic refresh: the factorization of the effective
// tangent is kept across iterations and steps (forces only are assembled) until one of
//  - there is none, or the tangent's pattern changed (contact pairs came or went);
//  - the step size differs by more than 20 % from the one it was made with (the inertia
//    part 1/(beta h^2) M then differs by more than 44 %);
//  - the residual contracted by less than tangent_reuse.contraction in the last iteration;
//  - the step has taken desired_iterations iterations and, at the observed rate, two more
//    would not reach the tolerance (the static integrator's tangent: reuse rule);
// then a new one is made at the current iterate. A rejected step forgets it (the integrator
// calls forget_factorization), so the retry starts from a fresh one.
bool NewmarkStep::needs_factorization(int k, double r, double r_previous, double target) const {
  if (!factor_valid_ || sys_.tangent().pattern_id != factor_pattern_) return true;
  if (std::abs(h_ - factor_h_) > 0.2 * factor_h_) return true;
  if (k == 0) return false;
  const double rate = r / r_previous;
  if (rate > s_.reuse_contraction) return true;
  return k >= s_.desired_iterations && r * rate * rate > target;
}

StepResult NewmarkStep::solve(const State& s0, double h) {
  StepResult res;
  Model& m = sys_.model();
  const int n = m.num_equations();
  begin(s0, h);
  const std::vector<double> f_ext0 = sys_.external_force();
  const std::vector<double> v0 = free_values(s0.v);

  // --- predictor: ah1 = ah0 (u1 = u0 + h v0 + h^2/2 ah0; Theta = h Omega0 + h^2/2 Ah0; ah = a in Newmark) ---
  sys_.set_time(s0.t + h);
  m.state().dt = h;
  // d v1 / d u1 (also with generalized-alpha): velocity-dependent forces (contact dashpots)
  // put their -df/dv into the tangent with it.
  m.state().velocity_per_displacement = s_.gamma / (s_.beta * h);
  std::vector<double> dq(n, 0.0);
  for (int e = 0; e < n; ++e) {
    const int d = m.equation_dof(e);
    if (d - m.node_first_dof(m.dof_node(d)) < 3)
      dq[e] = h * s0.v[d] + 0.5 * h * h * (s_.generalized_alpha() ? ahat_[d] : s0.a[d]);
  }
  for (const Rot& r : rot_) {
    const Eigen::Vector3d theta = r.R0 * (h * r.W0 + 0.5 * h * h * r.Ah0);  // spatial: exp(R0 Th) R0 = R0 exp(Th)
    for (int k = 0; k < 3; ++k) {
      const int e = m.equation(r.dof0 + k);
      if (e >= 0) dq[e] = theta[k];
    }
  }
  sys_.apply_increment(dq);
  std::vector<double> total = dq;  // the step's increment so far

  // --- Newton corrector ---
  std::vector<double> r, d;
  double last_correction = 0.0, r_previous = 0.0;
  int halvings = 0;  // of the last correction, by the line search
  double r_best = INFINITY;
  int stalled = 0;  // iterations in a row, within floor_band x tolerance, that did not halve the residual
  double floor_estimate = 0.0;  // residual_floor(), once per step
  using Tangent = NewmarkSettings::Tangent;
  const bool reuse = s_.tangent == Tangent::Reuse, krylov = s_.tangent == Tangent::Krylov;
  for (int k = 0;; ++k) {
    update_kinematics();
    // Full Newton and Krylov assemble the tangent in every iteration, modified Newton in the
    // first; reuse only when it factorizes (decided below, after the residual) or for K_p.
    const bool tangent_now =
        s_.tangent == Tangent::Full || krylov || k == 0 && (s_.tangent == Tangent::Modified || c_stiff_ > 0);
    try {
      sys_.evaluate(tangent_now);
    } catch (const Error& e) {
      res.failure = e.what();
      return res;
    }
    if (k == 0 && c_stiff_ > 0) CK_ = sys_.tangent();
    double scale = 0;
    residual(r, scale);
    res.residual_norm = norm(r);
    if (!std::isfinite(res.residual_norm)) {
      res.failure = "residual is not finite";
      return res;
    }
    if (s_.log_newton)
      run_.log("newmark: t = " + format_number(s0.t + h) + " iteration " + std::to_string(k) + " residual " +
               format_number(res.residual_norm) + " scale " + format_number(scale));
    const bool residual_ok = res.residual_norm <= s_.tolerance * scale;
    // The correction test has a round-off floor: once corrections are a few ulps of the
    // positions, the residual (~ ulp(x) / (beta h^2) M) cannot fall further.
    const bool increment_ok =
        k > 0 && (last_correction <= s_.increment_tolerance * norm(total) || last_correction <= roundoff_floor());
    // The residual's round-off floor: positions are rounded to ulp(x), and stiff members' forces
    // round with them (residual_floor). There the residual wanders instead of falling; within
    // floor_band times the tolerance, or below the floor that the tangent's diagonal gives (it
    // lies above the band in a long stiff filament), two iterations in a row that do not halve
    // it are as converged as the arithmetic allows.
    // A residual below what rounding the exact solution's positions would itself leave (the
    // estimate bounds each rounding by eps |x|; round-to-nearest errors have an RMS of ulp/sqrt(12),
    // 0.14-0.29 eps |x|, and the iterations do reach about a sixth of the estimate) is at the
    // floor already: a further correction only reshuffles round-off.
    constexpr double floor_band = 100.0, rounding_share = 0.25;
    if (k == 1) floor_estimate = residual_floor();  // from the tangent the first correction was solved with
    if (k > 0 && res.residual_norm <= std::max(floor_band * s_.tolerance * scale, floor_estimate))
      stalled = res.residual_norm > 0.5 * r_best ? stalled + 1 : 0;
    r_best = std::min(r_best, res.residual_norm);
    const bool floor_ok = stalled >= 2 || (k > 0 && res.residual_norm <= rounding_share * floor_estimate);
    if (floor_ok && s_.log_newton)
      run_.log("newmark: t = " + format_number(s0.t + h) + " converged at the residual's round-off floor (estimated " +
               format_number(floor_estimate) + ")");
    if (residual_ok || increment_ok || floor_ok) break;
    if (k == s_.max_iterations) {
      // Where the residual is largest: the place to look (a contact switching, a stiff element).
      int worst = 0;
      for (int e = 1; e < int(r.size()); ++e)
        if (std::abs(r[e]) > std::abs(r[worst])) worst = e;
      res.failure = "no convergence in " + std::to_string(k) + " Newton iterations (residual " +
                    format_number(res.residual_norm) + ", force scale " + format_number(scale) +
                    (r.size() ? ", largest " + format_number(std::abs(r[worst])) + " at " + sys_.model().dof_name(sys_.model().equation_dof(worst))
                              : std::string()) +
                    ")";
      return res;
    }
    // Line search: a correction that raised the residual is halved (up to 4 times) before
    // Newton goes on. Where contacts touch, the iterates otherwise cycle between two states
    // (a contact's overlap or closest feature flipping) and the step fails after
    // max_iterations; rotations halve exactly (exp(-d/2) exp(d) = exp(d/2)).
    if (s_.line_search && k > 0 && halvings < 4 && res.residual_norm > r_previous) {
      for (double& x : d) x *= -0.5;
      sys_.apply_increment(d);
      for (int e = 0; e < n; ++e) total[e] += d[e];
      for (double& x : d) x = -x;
      last_correction = norm(d);
      ++halvings;
      continue;
    }
    halvings = 0;
    const bool refactorize = reuse ? needs_factorization(k, res.residual_norm, r_previous, s_.tolerance * scale)
                                   : s_.tangent == Tangent::Full || k == 0;
    r_previous = res.residual_norm;
    bool solved = false;
    if (krylov && n > 0) {
      solved = krylov_solve(r, d);
      if (!solved) {
        ++res.factorizations;
        if (!factorize(res.failure)) return res;
      }
    } else if (refactorize && n > 0) {
      if (!tangent_now) {
        try {
          sys_.evaluate(true);
        } catch (const Error& e) {
          res.failure = e.what();
          return res;
        }
      }
      ++res.factorizations;
      if (!factorize(res.failure)) return res;
    }
    if (n > 0 && !solved) sys_.solve(r, d);
    sys_.apply_increment(d);
    for (int e = 0; e < n; ++e) total[e] += d[e];
    last_correction = norm(d);
    res.iterations = k + 1;
    ++run_.stats().newton_iterations;
  }
  res.converged = true;

  // --- local error (Zienkiewicz & Xie 1991): e = h^2 (beta - 1/6) (a1 - a0) ---
  const double c = std::abs(s_.beta - 1.0 / 6.0) * h * h;
  // Root mean square over the free DOFs (Hairer, Norsett & Wanner's norm): the maximum over DOFs
  // follows single high-frequency components and makes the controller reject often.
  double err2 = 0;
  int count = 0;
  const State& st = m.state();
  // Generalized-alpha: on the pseudo-accelerations, which carry the positions' update.
  const bool ga = s_.generalized_alpha();
  for (int e = 0; e < n; ++e) {
    const int dof = m.equation_dof(e);
    if (dof - m.node_first_dof(m.dof_node(dof)) < 3) {
      const double da = ga ? ahat1_[dof] - ahat_[dof] : st.a[dof] - s0.a[dof];
      const double x = c * da / length_scale;
      err2 += x * x;
      ++count;
    }
  }
  for (const Rot& rt : rot_) {
    int free = 0;
    for (int k = 0; k < 3; ++k) free += m.equation(rt.dof0 + k) >= 0;
    if (free) err2 += rotation_error2(rt, c * (rt.Ah - rt.Ah0)) * free / 3.0, count += free;
  }
  const double err = count ? std::sqrt(err2 / count) : 0.0;
  res.error = err / s_.error_tolerance;
  if (s_.log_error) {  // which DOFs dominate the estimate: each body's share, and its largest DOF
    const auto& bodies = m.bodies();
    std::string line = "newmark: error at t = " + format_number(s0.t + h) + " (dt " + format_number(h) + "): " +
                       format_number(res.error) + " x tolerance, " + std::to_string(res.iterations) + " iterations";
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      double st2 = 0, sr2 = 0, mx = 0; int worst = -1;
      for (int e = 0; e < n; ++e) {
        const int dof = m.equation_dof(e), node = m.dof_node(dof);
        if (node < bodies[b].first_node || node >= bodies[b].first_node + bodies[b].num_nodes) continue;
        const int local = dof - m.node_first_dof(node);
        if (local < 3) {
          const double da = ga ? ahat1_[dof] - ahat_[dof] : st.a[dof] - s0.a[dof];
          const double x = c * da / length_scale;
          st2 += x * x;
          if (std::abs(x) > mx) mx = std::abs(x), worst = dof;
        }
      }
      for (const Rot& rt : rot_) {
        if (rt.node < bodies[b].first_node || rt.node >= bodies[b].first_node + bodies[b].num_nodes) continue;
        const double x2 = rotation_error2(rt, c * (rt.Ah - rt.Ah0));
        sr2 += x2;
        if (std::sqrt(x2) > mx) mx = std::sqrt(x2), worst = rt.dof0;
      }
      line += "; " + bodies[b].name + ": translations " + format_number(std::sqrt(st2 / count) / s_.error_tolerance) +
              ", rotations " + format_number(std::sqrt(sr2 / count) / s_.error_tolerance) + ", largest " +
              format_number(mx / s_.error_tolerance) + (worst >= 0 ? " at " + m.dof_name(worst) : std::string());
    }
    run_.log(line);
  }

  // --- work of external and damping forces over the step (trapezoidal rule on the increment) ---
  const std::vector<double>& f_ext1 = sys_.external_force();
  std::vector<double> fd0, fd1;
  damping_force(v0, false, fd0);
  damping_force(free_values(st.v), true, fd1);
  for (int e = 0; e < n; ++e) {
    res.work.external += total[e] * 0.5 * (f_ext0[e] + f_ext1[e]);
    res.work.damping += total[e] * 0.5 * (fd0[e] + fd1[e]);
  }
  return res;
}

bool NewmarkStep::initial_acceleration(std::string& why) {
  Model& m = sys_.model();
  const int n = m.num_equations();
  begin(m.state(), 1.0);
  if (c_stiff_ > 0) CK_ = sys_.tangent();
  std::vector<double> r = sys_.residual(), fd;
  damping_force(free_values(m.state().v), true, fd);
  const auto& rn = inertia_.rotational_nodes();
  for (const Rot& rt : rot_) {
    if (rt.inertia < 0) continue;
    const Eigen::Matrix3d& J = rn[rt.inertia].J;
    const Eigen::Vector3d gyro = rt.R0 * rt.W0.cross(J * rt.W0);
    for (int k = 0; k < 3; ++k)
      if (rn[rt.inertia].eq[k] >= 0) r[rn[rt.inertia].eq[k]] -= gyro[k];
  }
  for (int e = 0; e < n; ++e) r[e] -= fd[e];
  SparseMatrix& M = sys_.scratch_matrix();
  if (M.pattern_id != sys_.tangent().pattern_id) M = sys_.tangent();
  M.set_zero();
  inertia_.add_translational(M, 1.0);
  inertia_.add_rotational(M, m, 1.0);
  if (n == 0) return true;
  const FactorResult f = sys_.factorize(M);
  ++run_.stats().factorizations;
  factor_valid_ = false;  // the solver now holds M's factorization
  if (!f.ok) {
    why = "the mass matrix is not positive definite (column " + std::to_string(f.failed_column) + ")";
    return false;
  }
  std::vector<double> a;
  sys_.solve(r, a);
  for (int e = 0; e < n; ++e) m.state().a[m.equation_dof(e)] = a[e];
  ahat_.clear();  // generalized-alpha starts from ah0 = a0 (begin() takes it from the state)
  return true;
}

}  // namespace tendril::newmark
