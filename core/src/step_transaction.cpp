#include "tendril/step_transaction.hpp"

#include <string>

namespace tendril {

StepTransaction::StepTransaction(Run& run, double dt) : run_(run) { run_.system().begin_step(dt); }

StepTransaction::~StepTransaction() {
  if (open_ && run_.system().in_step()) run_.system().reject_step();
}

bool StepTransaction::restart_if_outside_skin() {
  System& sys = run_.system();
  if (sys.search_covers_trial()) return false;
  if (restarts_ == max_restarts) {
    failed_ = true;
    return false;
  }
  ++restarts_;
  ++run_.stats().search_redos;
  run_.log("step at t = " + std::to_string(sys.step_start().t) +
           ": the trial moved beyond the contact search's skin; redoing the step with a search covering it (" +
           std::to_string(restarts_) + " of at most " + std::to_string(max_restarts) + ")");
  sys.restart_step_with_sweep();
  return true;
}

std::optional<std::string> StepTransaction::inadmissible() {
  std::optional<std::string> why = run_.system().inadmissible_trial();
  if (why) ++run_.stats().refused_steps;
  return why;
}

void StepTransaction::accept() {
  run_.system().accept_step();
  open_ = false;
}

void StepTransaction::reject() {
  run_.system().reject_step();
  open_ = false;
}

}  // namespace tendril
