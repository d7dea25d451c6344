#pragma once
// Checkpoints: the whole State (t, positions, orientations, velocities, accelerations,
// contribution histories) plus the integrator's own scalars (next step size, counters,
// accumulated work), as text with shortest round-trip doubles, so a resumed run continues
// to the bit. Written atomically (tendril::write_file_atomic).
#include <map>
#include <string>

#include <tendril/model.hpp>

namespace tendril::dynamics {

struct Checkpoint {
  std::string integrator;                 // "newmark" | "explicit"
  State state;
  std::map<std::string, double> scalars;  // h_next, steps, work_external, ...
};

void write_checkpoint(const std::string& path, const Checkpoint& c, const Model& model);
// Reads and checks it against the model's layout (node and DOF counts); throws Error naming
// the file on any mismatch or damage.
Checkpoint read_checkpoint(const std::string& path, const Model& model);

}  // namespace tendril::dynamics
