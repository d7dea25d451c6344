#pragma once
// Common base of everything that adds energy, force and tangent to the model: elements
// (one object per body) and interactions (contact, confinement fields).
#include <cstdint>
#include <string>
#include <vector>

#include "tendril/coupling.hpp"
#include "tendril/sink.hpp"
#include "tendril/state.hpp"

namespace tendril {

class Contribution {
 public:
  virtual ~Contribution() = default;

  // Groups of global nodes this contribution couples; evaluate() writes one block per group
  // (by group index). Must stay valid until topology_version() changes.
  virtual const CouplingList& couplings() const = 0;
  // Changes whenever couplings() changes (e.g. a contact pair appears); the kernel then rebuilds
  // the matrix pattern and the solver's symbolic analysis. Constant for fixed topologies.
  virtual std::uint64_t topology_version() const { return 0; }

  // Named energy parts ("bending", "torsion", ...), reported by observers.
  virtual std::vector<std::string> energy_parts() const = 0;
  // Evaluates energy parts, internal force and tangent at the state, as sink.request() asks.
  virtual void evaluate(const StateView& state, LocalSink& sink) = 0;

  // False for contributions without a potential (friction, viscous damping): the conformance
  // suite then checks the tangent against the force only.
  virtual bool conservative() const { return true; }

  // History (stick anchors, active sets): prepare() is called before each step's first
  // evaluation, commit() after an accepted step, rollback() after a rejected one restores the
  // state of the last commit exactly.
  virtual void prepare(const StateView&) {}
  virtual void commit(const StateView&) {}
  virtual void rollback() {}
  // Opaque history for checkpoints; empty when there is none.
  virtual std::vector<double> save_history() const { return {}; }
  virtual void load_history(const std::vector<double>&) {}
};

}  // namespace tendril
