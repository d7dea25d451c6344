#pragma once
// The discrete system an integrator works on: assembled internal force, tangent and mass
// over the free equations, dead loads, tangent-space updates, save/restore of the state.
// Positions update additively, orientations multiplicatively (q <- exp(dtheta) q).
#include <memory>
#include <optional>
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

  // Evaluates every contribution at the current (trial) state: narrow-phase work only. Inside
  // a step the pattern is the one begin_step() fixed (a contribution that changes its couplings
  // here is a contract violation and an Error). Outside a step (an initial state, a state just
  // restored from a checkpoint) a candidate search runs first if the state is new to it.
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
  // Tangent dg/dq over free equations, valid after evaluate(true); evaluate(false) leaves it
  // as it was. Stored as its upper triangle, or whole (both triangles, Storage::Full) when
  // full_pattern(): then non-symmetric terms (a contribution's, an integrator's) have a place.
  const SparseMatrix& tangent() const { return K_; }
  // True when the solver is LU or some contribution declares a non-symmetric tangent
  // (contribution.hpp): the tangent, mass and scratch matrices then have full patterns.
  bool full_pattern() const;
  // Mass matrix in the same pattern (elements' mass()), assembled at the current state on
  // every call (rotary inertia follows the triads; growth changes masses).
  const SparseMatrix& mass();
  bool has_mass() const;
  // A matrix with the tangent's pattern and storage (for integrators forming K + c M).
  SparseMatrix& scratch_matrix() { return work_; }

  // q <- q (+) dq over free equations; tie slaves follow their masters.
  void apply_increment(const std::vector<double>& dq, double scale = 1.0);

  // --- the step transaction (contribution.hpp explains the contributions' side) ---
  // Starts a step at the current, committed state: keeps a copy of it (state and committed
  // histories), runs every contribution's begin_step (candidate search, lagged data) and fixes
  // the matrix pattern for the step (rebuilt here, and only here, when a topology changed).
  // dt: the step's size when the integrator knows it (StepContext::dt), else 0.
  void begin_step(double dt = 0.0);
  bool in_step() const { return in_step_; }
  // The committed state the step started from (valid inside a step).
  const State& step_start() const { return start_; }
  // True when every contribution's search still covers the current trial state.
  bool search_covers_trial() const;
  // The trial left some search's skin: back to the committed state, and a fresh search that
  // also covers the motion to the trial positions. The step then starts over.
  void restart_step_with_sweep();
  // After a converged trial: the first contribution's reason for refusing it (contribution.hpp,
  // inadmissible), prefixed by its name; none when every contribution admits it.
  std::optional<std::string> inadmissible_trial() const;
  // The trial state becomes the committed one (contributions' accept_step).
  void accept_step();
  // Back to the committed state and histories, bit for bit.
  void reject_step();
  int searches() const { return searches_; }  // candidate searches run so far

  // Between steps, at the committed state: bodies that may remesh insert nodes
  // (Element::remesh, e.g. a beam growing by injection); the model appends them
  // (Model::append_nodes), every contribution follows (on_layout_change), and the vectors,
  // the pattern and the solver's analysis are rebuilt. Old equations keep their numbers; the
  // new ones come last. True when the layout changed. Integrators that support remeshing
  // call it after every accepted step.
  bool remesh();

  // A trial configuration inside a step (time, positions, orientations), for line searches:
  // restoring one does not touch histories, which trials never change.
  struct Configuration {
    double t = 0.0;
    std::vector<double> x, q;
  };
  Configuration configuration() const;
  void set_configuration(const Configuration& c);

  // Whole-state copies with the committed histories, for checkpoints and tests; restore()
  // also ends any open step and makes the next evaluation outside a step search afresh.
  State save() const;
  void restore(const State& s);

  // The solver's kind may be changed at any time; choosing or leaving LU changes
  // full_pattern(), and the pattern is rebuilt at the next evaluation.
  LinearSolver& solver() { return solver_; }
  // Factorizes A (timed as "factorization") and reports the outcome.
  FactorResult factorize(const SparseMatrix& A);
  void solve(const std::vector<double>& b, std::vector<double>& x);  // timed as "solve"
  // The last factorization as a preconditioner (LinearSolver::apply_inverse), timed as "solve".
  void apply_inverse(const double* b, double* x);
  Timers& timers() { return timers_; }
  int pattern_rebuilds() const { return pattern_rebuilds_; }

 private:
  struct Assembly;
  void rebuild_pattern();
  void apply_prescribed();
  void update_slaves();  // tie slaves' positions from their masters
  void equation_terms(int dof, std::vector<std::pair<int, double>>& out) const;
  void search(const double* sweep_to, bool opens_step);  // contributions' begin_step, then the pattern
  double step_dt_ = 0.0;  // the open step's size (begin_step), for a redone step's search too
  bool pattern_stale() const;

  Model& model_;
  Timers& timers_;
  LinearSolver solver_;
  SparseMatrix K_, M_, work_;
  std::vector<double> g_, g_all_, f_ext_;
  std::vector<std::pair<std::string, double>> energy_parts_;
  std::unique_ptr<Assembly> assembly_;
  int pattern_rebuilds_ = 0;
  int searches_ = 0;
  bool in_step_ = false;
  bool searched_ = false;  // a search has seen the current committed state
  State start_;            // the committed state of the open step
};

}  // namespace tendril
