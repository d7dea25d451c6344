#pragma once
// Checkpoints: the whole State (t, positions, orientations, velocities, accelerations,
// contribution histories) plus the integrator's own scalars (next step size, counters,
// accumulated work), as text with shortest round-trip doubles, so a resumed run continues
// to the bit. Written atomically (tendril::write_file_atomic).
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include <tendril/model.hpp>
#include <tendril/system.hpp>

namespace tendril::dynamics {

struct Checkpoint {
  std::string integrator;                 // "newmark" | "explicit"
  State state;
  std::map<std::string, double> scalars;  // h_next, steps, work_external, ...
  std::map<std::string, std::vector<double>> vectors;  // the integrator's own arrays (pseudo-accelerations)
};

void write_checkpoint(const std::string& path, const Checkpoint& c, const Model& model);
// Reads and checks it against the model's layout (node and DOF counts); throws Error naming
// the file on any mismatch or damage.
Checkpoint read_checkpoint(const std::string& path, const Model& model);

// What a resumed run continues with, read from a checkpoint written by `integrator`.
struct Resumed {
  double h_next = 0.0;
  int steps = 0;
  double work_external = 0.0, work_damping = 0.0, damping_mass = 0.0;
  bool solver_ldlt = false;
  std::vector<double> pseudo_acceleration;  // generalized-alpha's; empty if the checkpoint has none
  // How the checkpoint's step was accepted, so the resumed run reports that step as it was.
  int last_iterations = 0;
  double last_residual = 0.0, last_error = 0.0;
  // A stop request that ended a run of rejections: the next accepted step must not grow.
  bool after_rejection = false;
};
// Restores the checkpoint's state into `sys` and returns the integrator's counters; throws
// Error naming the file if it belongs to another integrator or lacks an entry.
Resumed resume_from_checkpoint(const std::string& path, const std::string& integrator, System& sys);

// Checkpoints written while a run goes on, so a killed run (kill -9, a lost node) loses at
// most the steps since the last one: every N accepted steps and/or every M minutes of wall
// time, each as <stem>.<step><ext> next to checkpoint_file (checkpoint.000120.txt), written
// atomically; only the newest `keep` of them stay, older ones (also an earlier run's) are
// removed. Off without an output folder or with checkpoint: false.
class PeriodicCheckpoints {
 public:
  PeriodicCheckpoints(const std::string& output_dir, const std::string& checkpoint_file, bool enabled, int every_steps,
                      double every_minutes, int keep);
  // After an accepted step: whether a checkpoint is due now.
  bool due(int steps) const;
  void write(const Checkpoint& c, const Model& model, int steps);
  std::string path_for(int steps) const;

 private:
  std::string dir_, stem_, ext_;
  bool enabled_;
  int every_steps_, keep_;
  double every_seconds_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace tendril::dynamics
