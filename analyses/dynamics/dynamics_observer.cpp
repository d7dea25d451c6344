#include "dynamics_observer.hpp"

#include <filesystem>

#include <tendril/output.hpp>
#include <tendril/timers.hpp>

namespace tendril::analyses {

DynamicsObserver::DynamicsObserver(const ObserverArgs& args)
    : path_(output_path(args.output_dir, args.params.string("file"))), clock_(args.params.real("flush_interval")),
      table_({"step", "t", "dt", "newton_iterations"}) {}

void DynamicsObserver::observe(const Run& run, const StepInfo& info) {
  ScopedTimer timer(run.output_timers(), "output");
  if (!started_) {
    // A resumed run (first step > 0) keeps the earlier run's rows: the file is the whole history.
    started_ = true;
    if (info.first_step > 0) table_.resume_from(path_, info.first_step);
  }
  table_.begin_row(std::to_string(info.step) + "," + format_double(info.time) + "," + format_double(info.dt) + "," +
                   std::to_string(info.newton_iterations));
  for (const auto& [name, value] : info.scalars) table_.put(name, value);
  if (clock_.due()) flush();
}

void DynamicsObserver::end(const Run& run, bool) {
  ScopedTimer timer(run.output_timers(), "output");
  flush();
}

void DynamicsObserver::flush() {
  const std::string text = table_.text();
  clock_.write([&] {
    make_directories(std::filesystem::path(path_).parent_path().string());
    write_file_atomic(path_, text, /*durable=*/false);
  });
}

}  // namespace tendril::analyses
