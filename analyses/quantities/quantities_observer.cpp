#include "quantities_observer.hpp"

#include <filesystem>

#include <tendril/output.hpp>
#include <tendril/timers.hpp>

namespace tendril::analyses {

QuantitiesObserver::QuantitiesObserver(const ObserverArgs& args)
    : path_(output_path(args.output_dir, args.params.string("file"), args.params.where("file"))),
      clock_(args.params.real("flush_interval")),
      table_({"step", "time", "load_factor"}) {}

void QuantitiesObserver::observe(const Run& run, const StepInfo& info) {
  ScopedTimer timer(run.output_timers(), "output");
  const Model& model = run.system().model();
  const StateView view = model.view();
  if (!started_) {
    started_ = true;
    if (info.first_step > 0) table_.resume_from(path_, info.first_step);
  }
  table_.begin_row(std::to_string(info.step) + "," + format_double(info.time) + "," + format_double(info.load_factor));
  for (const Body& b : model.bodies())
    for (const auto& [name, value] : b.element->quantities(view)) table_.put(b.name + "." + name, value);
  for (const Interaction& in : model.interactions())
    if (in.model)
      for (const auto& [name, value] : in.model->quantities(view)) table_.put(in.name + "." + name, value);
  for (const auto& [name, value] : info.scalars) table_.put("integrator." + name, value);
  if (clock_.due()) flush();
}

void QuantitiesObserver::end(const Run& run, bool) {
  ScopedTimer timer(run.output_timers(), "output");
  flush();
}

void QuantitiesObserver::flush() {
  const std::string text = table_.text();
  clock_.write([&] {
    make_directories(std::filesystem::path(path_).parent_path().string());
    write_file_atomic(path_, text, /*durable=*/false);
  });
}

}  // namespace tendril::analyses
