#include "summary_observer.hpp"

#include <filesystem>

#include <tendril/linear_solver.hpp>
#include <tendril/output.hpp>
#include <tendril/timers.hpp>

#include "json.hpp"

namespace tendril::analyses {
namespace {

std::string key(const std::string& k) { return json_string(k) + ": "; }

}  // namespace

SummaryObserver::SummaryObserver(const ObserverArgs& args)
    : path_(output_path(args.output_dir, args.params.string("file"), args.params.where("file"))), start_(std::chrono::steady_clock::now()) {}

void SummaryObserver::begin(const Run& run) {
  ScopedTimer timer(run.output_timers(), "output");
  start_ = std::chrono::steady_clock::now();
  started_ = true;
  make_directories(std::filesystem::path(path_).parent_path().string());
  write_file_atomic(path_, render(run, Status::Running));
}

void SummaryObserver::record_energy(const Run& run, int step) {
  const System& system = run.system();
  energy_parts_ = system.energy_parts();
  energy_total_ = system.energy();
  energy_step_ = step;
  energy_time_ = system.time();
}

// Energies are taken at observed steps, which are accepted states: after a failure the
// system may hold a diverged Newton iterate, which is not what the run reached.
void SummaryObserver::observe(const Run& run, const StepInfo& info) {
  record_energy(run, info.step);
  observed_ = true;
}

void SummaryObserver::end(const Run& run, bool success) {
  ScopedTimer timer(run.output_timers(), "output");
  if (!observed_) record_energy(run, run.stats().steps);
  make_directories(std::filesystem::path(path_).parent_path().string());
  // The kernel's outcome says how the run ended (stopped, incomplete); `success` alone when
  // an older kernel left it unset.
  const RunOutcome o = run.stats().outcome;
  const Status st = o == RunOutcome::Stopped      ? Status::Stopped
                    : o == RunOutcome::Incomplete ? Status::Incomplete
                    : o == RunOutcome::Failed     ? Status::Failed
                    : success                     ? Status::Finished
                                                  : Status::Failed;
  write_file_atomic(path_, render(run, st));
}

std::string SummaryObserver::render(const Run& run, Status status) const {
  const System& system = run.system();
  const Model& model = system.model();
  const RunStats& stats = run.stats();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const char* status_text = status == Status::Running      ? "running"
                            : status == Status::Finished   ? "finished"
                            : status == Status::Stopped    ? "stopped"
                            : status == Status::Incomplete ? "incomplete"
                                                           : "failed";
  const char* success_text = status == Status::Running ? "null" : status == Status::Finished ? "true" : "false";

  std::string j = "{\n";
  j += "  " + key("scene_file") + json_string(run.scene_file()) + ",\n";
  j += "  " + key("status") + json_string(status_text) + ",\n";
  j += "  " + key("success") + success_text + ",\n";
  j += "  " + key("stop_reason") + json_string(stats.stop_reason) + ",\n";
  j += "  " + key("time") + json_number(system.time()) + ",\n";
  j += "  " + key("steps") + json_number((long long)stats.steps) + ",\n";
  j += "  " + key("rejected_steps") + json_number((long long)stats.rejected_steps) + ",\n";
  j += "  " + key("refused_steps") + json_number((long long)stats.refused_steps) + ",\n";
  j += "  " + key("newton_iterations") + json_number((long long)stats.newton_iterations) + ",\n";
  j += "  " + key("factorizations") + json_number((long long)stats.factorizations) + ",\n";

  std::vector<std::pair<std::string, double>> parts = energy_parts_;
  double total = energy_total_;
  int estep = energy_step_;
  double etime = energy_time_;
  if (status == Status::Running) {  // nothing observed yet: the initial state as the kernel has it
    parts = system.energy_parts();
    total = system.energy();
    estep = 0;
    etime = system.time();
  }
  j += "  " + key("energy") + "{\n";
  j += "    " + key("step") + json_number((long long)estep) + ",\n";
  j += "    " + key("time") + json_number(etime) + ",\n";
  j += "    " + key("parts") + "{";
  for (std::size_t i = 0; i < parts.size(); ++i)
    j += std::string(i ? "," : "") + "\n      " + key(parts[i].first) + json_number(parts[i].second);
  j += parts.empty() ? "},\n" : "\n    },\n";
  j += "    " + key("total") + json_number(total) + "\n  },\n";

  j += "  " + key("wall_time") + "{\n";
  j += "    " + key("total") + json_number(started_ ? wall : 0.0) + ",\n";
  j += "    " + key("phases") + "{";
  const auto& phases = run.output_timers().all();
  bool first = true;
  for (const auto& [phase, seconds] : phases) {
    j += std::string(first ? "" : ",") + "\n      " + key(phase) + json_number(seconds);
    first = false;
  }
  j += phases.empty() ? "}\n  },\n" : "\n    }\n  },\n";

  j += "  " + key("plugins") + "[";
  const auto plugins = run.loaded_plugins();
  for (std::size_t i = 0; i < plugins.size(); ++i) j += std::string(i ? ", " : "") + json_string(plugins[i]);
  j += "],\n";

  j += "  " + key("model") + "{\n";
  j += "    " + key("nodes") + json_number((long long)model.num_nodes()) + ",\n";
  j += "    " + key("dofs") + json_number((long long)model.num_dofs()) + ",\n";
  j += "    " + key("equations") + json_number((long long)model.num_equations()) + ",\n";
  j += "    " + key("bodies") + "[";
  for (std::size_t i = 0; i < model.bodies().size(); ++i) {
    const Body& b = model.bodies()[i];
    j += std::string(i ? "," : "") + "\n      {" + key("name") + json_string(b.name) + ", " + key("element") +
         json_string(b.element_type) + ", " + key("nodes") + json_number((long long)b.num_nodes) + ", " +
         key("quantities") + "{";
    const auto q = b.element->quantities(model.view());
    for (std::size_t k = 0; k < q.size(); ++k) j += std::string(k ? ", " : "") + key(q[k].first) + json_number(q[k].second);
    j += "}}";
  }
  j += model.bodies().empty() ? "],\n" : "\n    ],\n";
  j += "    " + key("interactions") + "[";
  for (std::size_t i = 0; i < model.interactions().size(); ++i) {
    const Interaction& in = model.interactions()[i];
    j += std::string(i ? "," : "") + "\n      {" + key("name") + json_string(in.name) + ", " + key("type") +
         json_string(in.type) + ", " + key("quantities") + "{";
    if (in.model) {
      const auto st = in.model->quantities(model.view());
      for (std::size_t k = 0; k < st.size(); ++k)
        j += std::string(k ? ", " : "") + key(st[k].first) + json_number(st[k].second);
    }
    j += "}}";
  }
  j += model.interactions().empty() ? "]\n  },\n" : "\n    ]\n  },\n";

  // What other observers report (e.g. the last order parameters and the phase), by name.
  j += "  " + key("observers") + "{";
  bool any = false;
  for (const auto& [name, observer] : run.observers()) {
    if (observer == this) continue;
    const std::vector<SummaryItem> items = observer->summary_items();
    if (items.empty()) continue;
    j += std::string(any ? "," : "") + "\n    " + key(name) + "{";
    for (std::size_t k = 0; k < items.size(); ++k)
      j += std::string(k ? ", " : "") + key(items[k].key) +
           (items[k].is_text ? json_string(items[k].text) : json_number(items[k].number));
    j += "}";
    any = true;
  }
  j += any ? "\n  },\n" : "},\n";

  j += "  " + key("solver") + "{" + key("backend") + json_string(LinearSolver::backend_description()) + "}\n";
  j += "}\n";
  return j;
}

}  // namespace tendril::analyses
