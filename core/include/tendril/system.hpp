#pragma once
// The discrete system an integrator works on: assembled internal force, tangent and mass
// over the free equations, dead loads, tangent-space updates, save/restore of the state.
// Positions update additively, orientations multiplicatively (q <- exp(dtheta) q).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tendril/linear_solver.hpp"
#include "tendril/model.hpp"
#include "tendril/sparse_matrix.hpp"
#include "tendril/timers.hpp"

namespace tendril {

class System {
 public:
  System(Model& model, Timers& timers);
  ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  Model& model() { return model_; }
  const Model& model() const { return model_; }
  int num_equations() const { return model_.num_equations(); }

  // Moves time to t: prescribed DOFs take their values at t, loads are scaled to t.
  void set_time(double t);
  double time() const { return model_.state().t; }

  // Evaluates every contribution at the current state (interactions update their contact sets
  // first). Rebuilds the matrix pattern only when some topology_version() changed.
  void evaluate(bool with_tangent);
  double energy() const;  // total internal energy (conservative parts)
  // Named energy parts "body.part" / "interaction.part", in a fixed order per pattern.
  const std::vector<std::pair<std::string, double>>& energy_parts() const { return energy_parts_; }
  // Over free equations:
  const std::vector<double>& internal_force() const { return g_; }     // dE/dq
  const std::vector<double>& external_force() const { return f_ext_; } // dead loads at time()
  std::vector<double> external_force_rate() const;                     // d f_ext / dt at time()
  std::vector<double> residual() const;                                // f_ext - g
  // Full internal force over all DOFs (reactions at constrained DOFs are -g there + loads).
  // A tie's slave entry is moved to its masters with the tie's weights (and is zero).
  const std::vector<double>& internal_force_all_dofs() const { return g_all_; }
  // Tangent dg/dq over free equations (upper triangle), valid after evaluate(true);
  // evaluate(false) leaves it as it was.
  const SparseMatrix& tangent() const { return K_; }
  // Mass matrix in the same pattern (elements' mass()), assembled at the current state on
  // every call (rotary inertia follows the triads; growth changes masses).
  const SparseMatrix& mass();
  bool has_mass() const;
  // A matrix with the tangent's pattern (for integrators forming K + c M).
  SparseMatrix& scratch_matrix() { return work_; }

  // q <- q (+) dq over free equations; tie slaves follow their masters.
  void apply_increment(const std::vector<double>& dq, double scale = 1.0);

  // Step control: whole-state copies (positions, orientations, velocities, histories).
  State save() const;
  void restore(const State& s);
  void prepare_step();  // contributions' prepare()
  void commit_step();   // contributions' commit()
  void rollback_step(); // contributions' rollback()

  LinearSolver& solver() { return solver_; }
  // Factorizes A (timed as "factorization") and reports the outcome.
  FactorResult factorize(const SparseMatrix& A);
  void solve(const std::vector<double>& b, std::vector<double>& x);  // timed as "solve"
  Timers& timers() { return timers_; }
  int pattern_rebuilds() const { return pattern_rebuilds_; }

 private:
  struct Assembly;
  void rebuild_pattern();
  void apply_prescribed();
  void update_slaves();  // tie slaves' positions from their masters
  void equation_terms(int dof, std::vector<std::pair<int, double>>& out) const;

  Model& model_;
  Timers& timers_;
  LinearSolver solver_;
  SparseMatrix K_, M_, work_;
  std::vector<double> g_, g_all_, f_ext_;
  std::vector<std::pair<std::string, double>> energy_parts_;
  std::unique_ptr<Assembly> assembly_;
  int pattern_rebuilds_ = 0;
};

}  // namespace tendril
