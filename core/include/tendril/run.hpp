#pragma once
// What an integrator drives and what observers see: the model, its system, counters and
// timers, the output folder, and progress reporting.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tendril/system.hpp"
#include "tendril/timers.hpp"

namespace tendril {

struct StepInfo {
  int step = 0;              // accepted steps so far (0 = initial state)
  double time = 0.0;         // (pseudo-)time after the step
  double dt = 0.0;
  int newton_iterations = 0; // in this step
  double load_factor = 0.0;  // statics: the load factor (= pseudo-time); dynamics: 0
  double residual_norm = 0.0;
  bool final = false;        // the last call of the run
  // The step this run began at: 0, or a resumed run's first step (an observer resumed into
  // its folder keeps the earlier run's rows before it; with every: N it may first see a later one).
  int first_step = 0;
  // The integrator's own numbers after the step, by name (dynamics: "kinetic", "internal",
  // "work_external", "work_damping", "balance", "error_estimate"); observers write them.
  std::vector<std::pair<std::string, double>> scalars;
};

// How a run ended, decided by the kernel (run_scene) from stop_reason and the signals it
// caught, so every integrator's stops mean the same: finished (t_end or the scene's own stop
// condition reached), stopped (SIGINT/SIGTERM or another stop request), incomplete (max_steps
// or wall_time before the end), failed (an error).
enum class RunOutcome { Running, Finished, Stopped, Incomplete, Failed };
inline const char* to_string(RunOutcome o) {
  switch (o) {
    case RunOutcome::Running: return "running";
    case RunOutcome::Finished: return "finished";
    case RunOutcome::Stopped: return "stopped";
    case RunOutcome::Incomplete: return "incomplete";
    case RunOutcome::Failed: return "failed";
  }
  return "?";
}

struct RunStats {
  int steps = 0;
  int rejected_steps = 0;
  int newton_iterations = 0;
  int factorizations = 0;
  int search_redos = 0;      // steps redone because a trial left a contact search's skin
  int refused_steps = 0;     // converged trials refused as inadmissible (contact too deep, tunnelling)
  std::string stop_reason;
  RunOutcome outcome = RunOutcome::Running;  // set by the kernel when the run ends
};

class Observer;

// One number or text an observer reports for the run's summary (summary.json), e.g. the last
// order parameters and the phase.
struct SummaryItem {
  std::string key;
  double number = 0;
  std::string text;
  bool is_text = false;
};

class Run {
 public:
  virtual ~Run() = default;
  virtual System& system() = 0;
  virtual const System& system() const = 0;
  virtual RunStats& stats() = 0;
  virtual const RunStats& stats() const = 0;
  virtual Timers& timers() = 0;
  virtual const std::string& output_dir() const = 0;
  virtual const std::string& scene_file() const = 0;
  virtual std::vector<std::string> loaded_plugins() const = 0;  // library paths
  // Integrators call this after the initial state and after every accepted step; the kernel
  // forwards it to observers (respecting their `every:`), prints progress and counts steps.
  virtual void step_accepted(const StepInfo& info) = 0;
  // Estimated fraction done in [0,1] for the progress line's ETA (integrators set it).
  virtual void set_progress(double fraction) = 0;
  // Log lines (plain, timestamped; never interleaved badly with the progress line).
  virtual void log(const std::string& line) = 0;
  // True once the user asked the run to stop (SIGINT/SIGTERM) or a wall-clock limit passed;
  // integrators check it between steps and return normally with stats().stop_reason set.
  virtual bool stop_requested() const { return false; }
  // The scene's observers by name, for observers that gather what others report (summary).
  virtual std::vector<std::pair<std::string, const Observer*>> observers() const { return {}; }
  // Integrators call this just before they write a periodic checkpoint: every observer writes
  // what it has observed, so a run killed after the checkpoint resumes with no gap in its files.
  virtual void flush_observers() {}
  // Observers see a const Run, yet the time they spend writing belongs to the run's "output"
  // phase: the run hands them its timers, which it names when it is made.
  Timers& output_timers() const { return *output_timers_; }

 protected:
  // `timers` is the run's own (usually a member not yet constructed: only its address is kept).
  explicit Run(Timers& timers) : output_timers_(&timers) {}

 private:
  Timers* output_timers_;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Owns the time loop. Throws Error (with a clear message) when it cannot go on.
  virtual void run(Run& run) = 0;
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void begin(const Run&) {}
  virtual void observe(const Run& run, const StepInfo& info) = 0;
  // Called once at the end, also after a failed run (so what was written stays readable).
  // `success`: the run finished; run.stats().outcome says how it ended otherwise.
  virtual void end(const Run&, bool success) { (void)success; }
  // Write everything observed so far to the files (atomically), now rather than at the next
  // flush interval: called before a periodic checkpoint. Nothing to do by default.
  virtual void flush(const Run&) {}
  // What this observer contributes to the run's summary (its latest values); none by default.
  virtual std::vector<SummaryItem> summary_items() const { return {}; }
};

struct IntegratorArgs {
  const Params& params;
};

struct ObserverArgs {
  const Params& params;
  const Model& model;
  std::string name;        // the observer's name in the scene (defaults to its type)
  std::string output_dir;  // where to write (created by the kernel)
};

}  // namespace tendril
