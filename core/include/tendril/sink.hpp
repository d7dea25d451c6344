#pragma once
// Where contributions put what they evaluate. The kernel's implementation scatters local
// blocks straight into the reused sparse pattern (no triplets, no sorting).
//
// Local DOF order in a group: node by node in the group's order, each node's DOFs in turn
// ([ux uy uz] or [ux uy uz rx ry rz]). m = sum of the group's node DOF counts.

namespace tendril {

struct EvalRequest {
  bool energy = true;
  bool force = true;    // internal force g = dE/dq (gradient; the physical force is -g)
  bool tangent = false; // K = dg/dq, symmetric
};

class LocalSink {
 public:
  virtual ~LocalSink() = default;
  const EvalRequest& request() const { return request_; }
  // Adds group g's local internal force (m values, may be null if !request().force) and local
  // tangent (m*m, row-major, symmetric; may be null if !request().tangent).
  // Thread-safe for concurrent calls whose groups share no node.
  virtual void add(int group, const double* force, const double* tangent) = 0;
  // Adds to named energy part `part` (index into the contribution's energy_parts()).
  virtual void add_energy(int part, double value) = 0;

 protected:
  EvalRequest request_;
};

}  // namespace tendril
