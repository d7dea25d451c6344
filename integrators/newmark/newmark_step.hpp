#pragma once
// One implicit Newmark step from a converged state n to t_n + h: predictor, Newton
// corrector on the dynamic residual, the local error estimate and the step's work.
//
// Translations: the classical Newmark relations (Newmark 1959)
//   a1 = (u1 - u0 - h v0 - h^2 (1/2 - beta) a0) / (beta h^2),  v1 = v0 + h ((1 - gamma) a0 + gamma a1).
// Rotations: the same relations on the material (convected) quantities of Simo & Vu-Quoc
// (1988, Box 1): Theta = log(R0^T R1), Omega = R^T omega, A = R^T alpha, so that
//   Theta = h Omega0 + h^2 ((1/2 - beta) A0 + beta A1),  Omega1 = Omega0 + h ((1 - gamma) A0 + gamma A1),
// with the inertia moment R1 (J A1 + Omega1 x J Omega1). State stores spatial omega = R Omega
// and alpha = R A (the kernel's convention for rotational velocities).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <tendril/run.hpp>

#include "dynamics_run.hpp"
#include "inertia.hpp"
#include "newmark_settings.hpp"

namespace tendril::newmark {

struct StepResult {
  bool converged = false;
  int iterations = 0;
  int factorizations = 0;  // numeric factorizations of the effective tangent in this attempt
  double residual_norm = 0.0;
  double error = 0.0;  // local error estimate / tolerance (<= 1: acceptable)
  dynamics::Work work; // work of this step
  std::string failure;
};

class NewmarkStep {
 public:
  NewmarkStep(Run& run, const NewmarkSettings& s, dynamics::Inertia& inertia);

  // Rayleigh coefficients in use (damping.ratio resolved by the caller).
  void set_damping(double mass_coefficient, double stiffness_coefficient) { c_mass_ = mass_coefficient, c_stiff_ = stiffness_coefficient; }
  double length_scale = 1.0;

  // Solves the step from `s0` (the model must be at s0, prepared, inertia assembled at s0).
  // On failure the model is left where Newton stopped; the caller restores s0.
  StepResult solve(const State& s0, double h);

  // a0 from M a0 = f_ext - g - C v0 - gyroscopic moments at the current (evaluated) state.
  // False (and a = 0 kept) when the mass matrix is not positive definite.
  bool initial_acceleration(std::string& why);

  // Generalized-alpha's pseudo-accelerations (per DOF; rotations: material A-hat), the step's
  // trial values become the state's with commit() once the step is accepted. Empty: taken
  // from the state's accelerations at the next step (a fresh start: ah0 = a0).
  void commit() { ahat_ = ahat1_; }
  const std::vector<double>& pseudo_acceleration() const { return ahat_; }
  void set_pseudo_acceleration(std::vector<double> ah) { ahat_ = std::move(ah); }
  // After a layout change that appended nodes (growth by injection): the new DOFs start from
  // their accelerations (ah0 = a0, as at a fresh start), the others keep theirs.
  void extend_pseudo_acceleration(const State& s);
  // The kept factorization is no longer the effective tangent's (another matrix was factorized).
  void forget_factorization() { factor_valid_ = false; }
  // The kind of the next factorization is LDL^T (a checkpoint keeps it): after the switch to
  // LDL^T and until a factorization finds the effective tangent definite again.
  bool next_factorization_ldlt() const { return sys_.solver().kind() == Factorization::LDLT && !definite_again_; }
  int ldlt_switches_ = 0, cholesky_returns_ = 0;  // counted for the run's last log line

 private:
  struct Rot {  // a 6-DOF node during the step
    int node = -1, dof0 = -1, inertia = -1;  // index into inertia.rotational_nodes() or -1
    Eigen::Matrix3d R0;
    Eigen::Vector3d W0, A0, W, A, Theta;     // material angular velocity/acceleration, step rotation
    Eigen::Vector3d Ah0, Ah;                 // material pseudo-accelerations (generalized-alpha)
    // Error norm: a rotation counts as the displacement it gives at the node's radius of
    // gyration, sqrt(dTheta^T J dTheta / m), J / m (m: the node's translational mass); 0 where
    // the node has no free translational mass (its rotation then counts in rad).
    Eigen::Matrix3d J_per_mass = Eigen::Matrix3d::Zero();
  };
  // The squared error-norm weight of a rotation error dTheta (material) at node r.
  double rotation_error2(const Rot& r, const Eigen::Vector3d& dTheta) const;
  void begin(const State& s0, double h);
  void update_kinematics();
  // f_ext - g - inertia - damping over the free equations; also the force scale.
  void residual(std::vector<double>& r, double& scale);
  void damping_force(const std::vector<double>& v_free, bool end_of_step, std::vector<double>& f) const;
  // S = the effective tangent (stiffness, damping, inertia) at the current iterate and h.
  void build_effective(SparseMatrix& S);
  bool factorize(std::string& why);
  // newton: krylov: d from GMRES on the effective tangent preconditioned by the kept
  // factorization; false when there is none or GMRES did not converge (rule in newmark_step.cpp).
  bool krylov_solve(const std::vector<double>& r, std::vector<double>& d);
  // newton: reuse: whether iteration k needs a new factorization (rule in newmark_step.cpp).
  bool needs_factorization(int k, double r, double r_previous, double target) const;
  // S += the exact linearization of the rotational inertia and mass-damping moments (full S).
  void add_exact_rotational_inertia(SparseMatrix& S, double cm) const;
  double roundoff_floor() const;  // size of a correction that only moves positions by round-off
  // The residual's round-off floor from the last assembled tangent: sqrt(sum (K_ee eps |x_e|)^2).
  double residual_floor() const;
  std::vector<double> free_values(const std::vector<double>& per_dof) const;

  Run& run_;
  System& sys_;
  const NewmarkSettings& s_;
  dynamics::Inertia& inertia_;
  double c_mass_ = 0.0, c_stiff_ = 0.0;
  // step data
  const State* s0_ = nullptr;
  double h_ = 0.0;
  std::vector<Rot> rot_;
  SparseMatrix CK_;  // stiffness-proportional damping: the tangent at the step's predictor
  std::vector<int> node_rot_;  // node -> index into rot_, or -1
  std::vector<double> ahat_, ahat1_;  // pseudo-accelerations at t_n and the step's trial
  // The factorization the solver holds (newton: reuse): valid, its pattern and step size.
  bool factor_valid_ = false;
  std::uint64_t factor_pattern_ = 0;
  double factor_h_ = 0.0;
  int factor_n_ = -1;            // its number of equations
  SparseMatrix effective_;       // newton: krylov: the effective tangent GMRES solves
  bool definite_again_ = false;  // the last LDL^T factorization had no negative pivot
 public:
  long long krylov_iterations_ = 0;  // GMRES iterations (products with the effective tangent)
};

}  // namespace tendril::newmark
