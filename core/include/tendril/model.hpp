#pragma once
// The model: bodies (each one Element), interactions, nodes, the global DOF numbering,
// boundary conditions and dead loads. Knows no physics.
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tendril/element.hpp"
#include "tendril/error.hpp"
#include "tendril/interaction.hpp"
#include "tendril/linear_solver.hpp"
#include "tendril/state.hpp"
#include "tendril/time_function.hpp"

namespace tendril {

struct Body {
  std::string name;
  std::string element_type;
  int first_node = 0;
  int num_nodes = 0;
  std::unique_ptr<Element> element;
};

struct Interaction {
  std::string name;  // from the scene, or the type
  std::string type;
  std::vector<int> bodies;  // indices into Model::bodies()
  std::unique_ptr<ContactModel> model;
};

// DOF indices: node_first_dof(n) + local, local 0..2 translations, 3..5 rotations.
struct Constraint {
  int dof = -1;
  TimeFunctionPtr value;  // null: held at zero displacement/rotation; else prescribed value(t)
};
struct PointLoad {
  int dof = -1;
  double magnitude = 0.0;  // force (N) or moment (N m), dead load, spatial frame
  TimeFunctionPtr scale;   // null: constant 1
};

// A linear multi-point constraint ("tie") on translational DOFs, u = x - X:
//   u[slave] = sum_k weight_k u[master_k] + offset(t).
// The slave is eliminated (master-slave elimination): it gets no equation, its internal
// force, loads and mass go to the masters' equations with the same weights (T^T), and its
// position follows the masters. Masters may be free, fixed, prescribed, or slaves of other
// ties (chains are substituted in finalize(); cycles are refused).
struct TieTerm {
  int node = -1;       // global node index
  int component = 0;   // 0, 1, 2 = ux, uy, uz (rotations cannot be tied)
  double weight = 1.0;
};
struct Tie {
  TieTerm slave;  // its weight is ignored
  std::vector<TieTerm> masters;
  TimeFunctionPtr offset;  // null: none
  SourceLocation where;    // where the tie came from, for messages (empty: built in code)
};
// A tie after finalize(), in DOF indices, with chains substituted: no master is a slave,
// each master DOF appears once (weights summed) and offsets are collected with their factors.
struct ResolvedTie {
  int slave = -1;
  std::vector<std::pair<int, double>> masters;               // (DOF, weight)
  std::vector<std::pair<double, TimeFunctionPtr>> offsets;   // (factor, offset(t))
};

// Everything that evolves in time; copied whole to reject a step or write a checkpoint.
struct State {
  double t = 0.0;
  double dt = 0.0;
  // d v / d x of the integrator's update within the step (implicit dynamics: Newmark's
  // gamma/(beta dt)); 0 in statics. Velocity-dependent forces add it times -df/dv to the tangent.
  double velocity_per_displacement = 0.0;
  std::vector<double> x;  // 3 per node
  std::vector<double> q;  // 4 per node
  std::vector<double> v;  // per DOF
  std::vector<double> a;  // per DOF
  std::vector<std::vector<double>> history;  // per contribution (bodies, then interactions)
  // Reference positions (3 per node) and orientations (4 per node) of the nodes inserted
  // since the model was built (Model::append_nodes): filled by System::save(), so that
  // restoring a state (a checkpoint) rebuilds the current mesh. Empty without insertions.
  std::vector<double> X_inserted, Q_inserted;
};

// The node a scene's `near: [x, y, z]` means: the nearest node of `body` (-1: of the whole
// model). Refused with an InputError at `where` when there is no node, or when the point lies
// farther from that node than the body's size (the diagonal of its bounding box): such a
// point is near nothing, and picking the body's extreme node would be silent nonsense.
int near_node(const class Model& model, const double p[3], int body, const SourceLocation& where);

class Model {
 public:
  Model();
  ~Model();
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  // --- building (the scene loader uses these; tests may too) ---
  // Adds a body's nodes (reference = mesh positions) and returns the body's index. The
  // element must have been created with first_node == num_nodes() before this call.
  int add_body(const std::string& name, const std::string& type, const Mesh& mesh,
               std::unique_ptr<Element> element);
  int add_interaction(Interaction interaction);
  void add_constraint(Constraint c);
  void add_load(PointLoad l);
  void add_tie(Tie t);
  // Numbers DOFs and equations, sets reference orientations; call after all bodies exist.
  // A body that may remesh (Element::remeshes) must be the last one, in a model without ties,
  // and every other contribution must follow layout changes; otherwise an Error says which.
  void finalize();

  // --- layout changes between steps (System::remesh) ---
  // Appends nodes to body `body` (the last one): reference and current state, velocities and
  // accelerations as given; DOFs and equations are renumbered (old ones keep their numbers,
  // the new DOFs are free and come last). Counts in layout_version().
  void append_nodes(int body, const std::vector<NewNode>& nodes);
  // 0 for the built model; +1 for every change of its nodes.
  std::uint64_t layout_version() const { return layout_version_; }
  int built_num_nodes() const { return built_num_nodes_; }  // nodes when finalize() ran
  bool may_remesh() const;

  // --- layout ---
  int num_nodes() const { return int(X_.size() / 3); }
  int num_dofs() const { return num_dofs_; }
  int num_equations() const { return num_equations_; }
  int node_dofs(int n) const { return node_dofs_[n]; }
  int node_first_dof(int n) const { return node_first_dof_[n]; }
  int dof_node(int dof) const { return dof_node_[dof]; }
  // Equation of a DOF, or -1 if the DOF has none: constrained, or the slave of a tie.
  int equation(int dof) const { return equation_[dof]; }
  int equation_dof(int eq) const { return equation_dof_[eq]; }

  std::vector<Body>& bodies() { return bodies_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  std::vector<Interaction>& interactions() { return interactions_; }
  const std::vector<Interaction>& interactions() const { return interactions_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  const std::vector<PointLoad>& loads() const { return loads_; }
  const std::vector<Tie>& ties() const { return ties_; }  // as added
  // After finalize(): one per slave DOF, and the tie a DOF is the slave of (-1: none).
  const std::vector<ResolvedTie>& resolved_ties() const { return resolved_ties_; }
  int slave_tie(int dof) const { return slave_tie_.empty() ? -1 : slave_tie_[dof]; }
  // "body 'plate' node 12 uz", for messages.
  std::string dof_name(int dof) const;
  int find_body(const std::string& name) const;  // -1 if absent
  // All contributions in evaluation order: bodies' elements, then interactions.
  std::vector<Contribution*> contributions() const;
  // The linear solver the scene chose (`solver: {type: lu}`); a System on this model starts
  // with it.
  Factorization linear_solver() const { return linear_solver_; }
  void set_linear_solver(Factorization f) { linear_solver_ = f; }

  // --- state ---
  const std::vector<double>& reference_positions() const { return X_; }
  const std::vector<double>& reference_orientations() const { return Q_; }
  State& state() { return state_; }
  const State& state() const { return state_; }
  StateView view() const;
  // Nearest node to a point (optionally within one body), for probes and node selections;
  // -1 only when there is no node. Distances are compared without overflow (any finite p).
  int nearest_node(const double p[3], int body = -1) const;
  // True for nodes the mesh marked as ghosts (control points beyond a surface's edge, e.g. a
  // shell's ghost row): geometric selections such as `plane:` skip them.
  bool ghost_node(int n) const { return !ghost_.empty() && ghost_[n]; }

 private:
  void resolve_ties();  // model_ties.cpp
  void number_dofs();    // node_first_dof_, dof_node_, num_dofs_
  void number_equations();  // equation_, equation_dof_ (constraints given, ties resolved)

  std::vector<Body> bodies_;
  std::vector<Interaction> interactions_;
  std::vector<Constraint> constraints_;
  std::unordered_map<int, std::size_t> constraint_index_;  // DOF -> entry of constraints_
  std::vector<PointLoad> loads_;
  std::vector<Tie> ties_;
  std::vector<ResolvedTie> resolved_ties_;
  std::vector<int> slave_tie_;  // per DOF, empty when the model has no ties
  std::vector<double> X_, Q_;
  std::vector<char> ghost_;  // per node; empty when no mesh marks ghosts
  std::vector<int> node_dofs_, node_first_dof_, dof_node_, equation_, equation_dof_;
  int num_dofs_ = 0, num_equations_ = 0;
  std::uint64_t layout_version_ = 0;
  int built_num_nodes_ = 0;
  Factorization linear_solver_ = Factorization::Cholesky;
  State state_;
};

}  // namespace tendril
