#pragma once
// One step of an integrator as a transaction on the System (system.hpp, contribution.hpp):
//
//   StepTransaction step(run, dt);                   // begin_step: search, pattern fixed
//   Result r;
//   do r = solve(); while (r.converged && step.restart_if_outside_skin());
//   if (r.converged) if (auto why = step.inadmissible()) ok = false;   // refuse, retry smaller
//   if (ok) step.accept(); else step.reject();       // reject restores to the bit
//
// A transaction left open (an exception, an early return) is rejected by the destructor, so
// the model is never left between steps.
#include <optional>
#include <string>

#include "tendril/run.hpp"

namespace tendril {

class StepTransaction {
 public:
  // dt: the step's size when the integrator knows it (a time step), 0 for a load step.
  explicit StepTransaction(Run& run, double dt = 0.0);
  ~StepTransaction();
  StepTransaction(const StepTransaction&) = delete;
  StepTransaction& operator=(const StepTransaction&) = delete;

  // After a converged trial: if it moved a primitive beyond a candidate search's skin, the
  // step goes back to its start with a search covering that motion (logged, counted in
  // RunStats::search_redos) and true is returned: solve again. After max_restarts restarts the
  // trial is taken as it is not (false is returned with failed() true): reject the step.
  bool restart_if_outside_skin();
  bool failed() const { return failed_; }
  // After a converged trial that the search covers: why a contribution refuses it (a contact
  // penetrating too deep, a primitive passing through another within the step; counted in
  // RunStats::refused_steps), none when it may be accepted. The integrator then rejects the
  // step and retries it smaller (a shorter dt, a smaller load increment).
  std::optional<std::string> inadmissible();
  void accept();
  void reject();

  static constexpr int max_restarts = 4;

 private:
  Run& run_;
  bool open_ = true;
  bool failed_ = false;
  int restarts_ = 0;
};

}  // namespace tendril
