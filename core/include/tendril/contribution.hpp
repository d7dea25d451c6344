#pragma once
// Common base of everything that adds energy, force and tangent to the model: elements
// (one object per body) and interactions (contact, confinement fields).
//
// The step transaction (System::begin_step / accept_step / reject_step, see system.hpp):
//
//   begin_step(committed)   once per step, at the last accepted state: candidate search
//                           (broad phase, with a skin), lagged data (friction's normal forces,
//                           tangent bases). The only place where couplings() may change.
//   evaluate(trial) ...     any number of trial states (Newton iterates, line-search trials):
//                           narrow phase only; inactive candidates add zero blocks. The trial
//                           history (e.g. a stick anchor's trial position) is a function of the
//                           committed history and the trial state, never accumulated across
//                           evaluations, so a trial can be repeated or abandoned freely.
//   search_covers(trial)    false when the trial state moved a primitive farther than the skin
//                           from where the search saw it: the kernel then redoes the step with
//                           a fresh search that also covers the trial positions.
//   inadmissible(c, trial)  after a converged trial, before accept: a reason when the step must
//                           be refused although it converged (a contact deeper than allowed, a
//                           primitive that passed through another between c and trial); the
//                           integrator then rejects it and retries a smaller step.
//   accept_step(trial)      the last evaluated trial history becomes the committed one.
//   (reject)                the kernel restores the state and load_history(committed): nothing
//                           to do here, since the committed history was never changed.
//
// save_history() returns the committed history (what a checkpoint stores); load_history()
// replaces it. Both are exact (bit for bit). A contribution may keep with it how it reported the
// accepted state (a contact law's lags of that step's beginning) and counters of work done; a
// resumed run's first look at that state (StepContext::opens_step false) then reports it as the
// uninterrupted run did, and a counter restored by a rejection does not go back.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tendril/coupling.hpp"
#include "tendril/sink.hpp"
#include "tendril/state.hpp"

namespace tendril {

// A change of the model's nodes between steps (a body inserted nodes, Element::remesh). Nodes
// [0, old_num_nodes) keep their indices and DOFs; nodes [old_num_nodes, num_nodes) are new and
// belong to the body whose node range is now [body_first_node, body_first_node + body_num_nodes).
struct LayoutChange {
  int old_num_nodes = 0;
  int num_nodes = 0;
  int body_first_node = 0;
  int body_num_nodes = 0;
  std::uint64_t version = 0;  // Model::layout_version() after the change
};

// What a contribution learns at the start of a step.
struct StepContext {
  double t0 = 0.0;  // time of the committed state
  // Non-null when the step is redone because its last trial left the search's skin: positions
  // (3 per node) of that trial. The search must then cover the motion from the committed
  // positions to these (e.g. boxes around both), so the redone step sees every contact.
  const double* sweep_to = nullptr;
  // False when the kernel only looks at a state outside a step: a resumed run's first state,
  // the state after a remesh. A contribution that saved how it reported its last accepted
  // state (its lags) may report it so then; a step, also a rejected step's retry, starts afresh.
  bool opens_step = true;
  // The step's size, when the integrator knows it (a time step; 0 for a static load step or a
  // look outside a step): e.g. a contact search sizing its skin for the motion to come.
  double dt = 0.0;
};

class Contribution {
 public:
  virtual ~Contribution() = default;

  // Groups of global nodes this contribution couples; evaluate() writes one block per group
  // (by group index). Must stay valid until topology_version() changes.
  virtual const CouplingList& couplings() const = 0;
  // Changes whenever couplings() changes (a contact candidate appears); only begin_step() may
  // change it. The kernel then rebuilds the matrix pattern and the solver's symbolic analysis,
  // once, before the step's first evaluation. Constant for fixed topologies.
  virtual std::uint64_t topology_version() const { return 0; }

  // Named energy parts ("bending", "torsion", ...), reported by observers.
  virtual std::vector<std::string> energy_parts() const = 0;
  // Evaluates energy parts, internal force and tangent at the state, as sink.request() asks.
  virtual void evaluate(const StateView& state, LocalSink& sink) = 0;

  // False for contributions without a potential (friction, viscous damping): the conformance
  // suite then checks the tangent against the force only.
  virtual bool conservative() const { return true; }
  // False when the tangent blocks are not symmetric (a follower load, an unlagged friction
  // linearisation): the blocks are then full d g_i / d q_j and used whole (sink.hpp has the
  // rule), the model's tangent gets a full pattern, and the scene must use the LU solver
  // (`solver: {type: lu}`). The conformance suite checks such a tangent against finite
  // differences of the force entry by entry instead of demanding symmetry. Constant for the
  // contribution's lifetime.
  virtual bool symmetric_tangent() const { return true; }

  // --- the step transaction (see the top of this file) ---
  virtual void begin_step(const StateView& /*committed*/, const StepContext&) {}
  virtual bool search_covers(const StateView& /*trial*/) const { return true; }
  // Why the trial may not be accepted (none: it may). `committed` is the step's start.
  virtual std::optional<std::string> inadmissible(const StateView& /*committed*/, const StateView& /*trial*/) const {
    return std::nullopt;
  }
  virtual void accept_step(const StateView& /*trial*/) {}
  virtual std::vector<double> save_history() const { return {}; }
  virtual void load_history(const std::vector<double>&) {}

  // --- layout changes (a body inserting nodes between steps, Element::remesh) ---
  // True when the contribution follows them: on_layout_change() then updates what it keeps
  // per node (couplings, node lists, histories) at the committed state. A model with a body
  // that may remesh refuses, when it is built, every contribution that says false.
  virtual bool follows_layout_changes() const { return false; }
  virtual void on_layout_change(const LayoutChange&, const StateView& /*committed*/) {}

  // Observer-facing scalar quantities at a state, by name (a closed shell's enclosed volume,
  // a contact model's active contacts, energy dissipated so far, ...).
  virtual std::vector<std::pair<std::string, double>> quantities(const StateView&) const { return {}; }
};

}  // namespace tendril
