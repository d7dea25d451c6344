// Running a scene: the Run the integrator drives, observers called after accepted steps,
// a progress line on a terminal (plain log lines otherwise), SIGINT/SIGTERM as a clean stop.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <new>
#include <sstream>

#include "tendril/format.hpp"
#include "tendril/output.hpp"
#include "tendril/scene.hpp"

namespace tendril {
namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int s) { g_signal = s; }

std::string duration(double s) {
  if (!(s >= 0) || s > 1e7) return "?";
  char b[32];
  if (s < 60) std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 3600) std::snprintf(b, sizeof b, "%dm%02ds", int(s) / 60, int(s) % 60);
  else std::snprintf(b, sizeof b, "%dh%02dm", int(s) / 3600, (int(s) / 60) % 60);
  return b;
}

class RunImpl final : public Run {
 public:
  // progress: a live line on a terminal, plain lines every few seconds otherwise, or none.
  enum class Progress { Terminal, Plain, None };
  RunImpl(LoadedScene& scene, PluginLoader& plugins, Progress progress)
      : Run(timers_), scene_(scene), plugins_(plugins), system_(scene.model, timers_),
        terminal_(progress == Progress::Terminal), silent_(progress == Progress::None),
        start_(std::chrono::steady_clock::now()) {}

  System& system() override { return system_; }
  const System& system() const override { return system_; }
  RunStats& stats() override { return stats_; }
  const RunStats& stats() const override { return stats_; }
  Timers& timers() override { return timers_; }
  const std::string& output_dir() const override { return scene_.output_dir; }
  const std::string& scene_file() const override { return scene_.file; }
  std::vector<std::string> loaded_plugins() const override { return plugins_.loaded(); }
  bool stop_requested() const override { return g_signal != 0; }
  void flush_observers() override {
    for (auto& o : scene_.observers) o.observer->flush(*this);
  }
  std::vector<std::pair<std::string, const Observer*>> observers() const override {
    std::vector<std::pair<std::string, const Observer*>> out;
    for (const auto& o : scene_.observers) out.push_back({o.name, o.observer.get()});
    return out;
  }

  void step_accepted(const StepInfo& given) override {
    if (first_step_ < 0) first_step_ = given.step;
    StepInfo info = given;
    info.first_step = first_step_;
    last_ = info;
    have_last_ = true;
    if (info.step > 0) stats_.steps = std::max(stats_.steps, info.step);
    for (std::size_t i = 0; i < scene_.observers.size(); ++i) {
      auto& o = scene_.observers[i];
      if (info.final || info.step % o.every == 0) {
        o.observer->observe(*this, info);
        last_observed_[i] = info.step;
      }
    }
    progress(info);
    progress_file(info);
  }

  void set_progress(double f) override {
    fraction_ = f;
    if (fraction_start_ < 0 && f > 0) fraction_start_ = f, fraction_start_time_ = elapsed();  // a resumed run's start
  }

  void log(const std::string& line) override {
    clear_progress();
    std::cerr << "[" << format_number(elapsed(), 4) << " s] " << line << std::endl;
  }

  void begin() {
    last_observed_.assign(scene_.observers.size(), -1);
    for (auto& o : scene_.observers) o.observer->begin(*this);
  }

  // Delivers the last state to observers that skipped it (every: N), then ends them: all see
  // the last state before any ends, so a summary gathers every observer's final values.
  void end(bool success, bool rethrow) {
    clear_progress();
    std::vector<bool> failed(scene_.observers.size(), false);
    auto guarded = [&](std::size_t i, auto&& call) {
      try {
        call(*scene_.observers[i].observer);
      } catch (const std::exception& e) {
        failed[i] = true;
        std::cerr << "observer '" << scene_.observers[i].name << "' failed to finish: " << e.what() << std::endl;
        if (rethrow) throw;  // a failed run keeps its own error
      }
    };
    for (std::size_t i = 0; i < scene_.observers.size(); ++i)
      if (have_last_ && last_observed_[i] != last_.step)
        guarded(i, [&](Observer& o) {
          StepInfo f = last_;
          f.final = true;
          o.observe(*this, f);
        });
    for (std::size_t i = 0; i < scene_.observers.size(); ++i)
      if (!failed[i]) guarded(i, [&](Observer& o) { o.end(*this, success); });
  }

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  void progress(const StepInfo& info) {
    if (silent_) return;
    const double now = elapsed();
    std::ostringstream line;
    line << "t=" << format_number(info.time, 6) << " step " << info.step << " dt=" << format_number(info.dt, 3) << " newton " << info.newton_iterations;
    if (fraction_ > 0 && fraction_ <= 1) line << " " << int(100 * fraction_) << "% ETA " << duration(eta_s(now));
    if (terminal_) {
      if (now - last_print_ < 0.1 && !info.final) return;
      std::string s = line.str();
      std::cerr << "\r" << s << std::string(s.size() < width_ ? width_ - s.size() : 0, ' ') << std::flush;
      width_ = s.size();
      shown_ = true;
    } else {
      if (now - last_print_ < 5.0 && !info.final && info.step != 0) return;
      std::cerr << "[" << format_number(now, 4) << " s] " << line.str() << std::endl;
    }
    last_print_ = now;
  }
  // Seconds to the end at this leg's pace (a resumed run counts from where it resumed); < 0: unknown.
  double eta_s(double now) const {
    if (!(fraction_ > fraction_start_ && fraction_start_ >= 0 && fraction_ <= 1)) return -1;
    return (now - fraction_start_time_) * (1 - fraction_) / (fraction_ - fraction_start_);
  }
  // progress.json in the output folder, every 10 s and at the last step, also with --quiet: what
  // a sweep or a batch script reads of a run that prints nothing. Best effort: a run does not
  // fail for its progress note (its outputs report a full disk).
  void progress_file(const StepInfo& info) {
    if (scene_.output_dir.empty()) return;
    const double now = elapsed();
    if (now - last_progress_file_ < 10.0 && !info.final) return;
    last_progress_file_ = now;
    const double eta = eta_s(now);
    std::ostringstream j;
    j << "{\"step\": " << info.step << ", \"time\": " << format_double(info.time)
      << ", \"fraction\": " << format_double(fraction_ >= 0 && fraction_ <= 1 ? fraction_ : 0.0)
      << ", \"elapsed_s\": " << format_double(now) << ", \"eta_s\": " << (eta >= 0 ? format_double(eta) : "null")
      << ", \"final\": " << (info.final ? "true" : "false") << "}\n";
    try {
      write_file_atomic(scene_.output_dir + "/progress.json", j.str(), /*durable=*/false);
    } catch (const std::exception&) {
    }
  }
  void clear_progress() {
    if (shown_) std::cerr << "\r" << std::string(width_, ' ') << "\r" << std::flush;
    shown_ = false;
  }

  LoadedScene& scene_;
  PluginLoader& plugins_;
  Timers timers_;
  System system_;
  RunStats stats_;
  bool terminal_, silent_;
  std::chrono::steady_clock::time_point start_;
  StepInfo last_;
  bool have_last_ = false;
  std::vector<int> last_observed_;
  int first_step_ = -1;  // of the first step_accepted call: 0, or where a resumed run began
  double fraction_ = 0, last_print_ = -1e9, last_progress_file_ = -1e9;
  double fraction_start_ = -1, fraction_start_time_ = 0;
  std::size_t width_ = 0;
  bool shown_ = false;
};

// How a run that returned normally ended, from the integrator's stop_reason: one rule for
// every integrator. A signal the kernel caught overrides whatever the integrator said.
RunOutcome classify_stop(RunStats& stats, int signal) {
  if (signal) {
    stats.stop_reason = "stopped by signal " + std::to_string(signal) +
                        (stats.stop_reason.empty() ? std::string() : " (" + stats.stop_reason + ")");
    return RunOutcome::Stopped;
  }
  const std::string& r = stats.stop_reason;
  auto starts = [&](const char* p) { return r.rfind(p, 0) == 0; };
  if (starts("stopped")) return RunOutcome::Stopped;                              // "stopped on request"
  if (starts("max_steps") || starts("wall_time")) return RunOutcome::Incomplete;  // the end was not reached
  return RunOutcome::Finished;  // "t_end reached", "stop_when reached", "stop.displacement reached", ...
}

}  // namespace

RunStats run_scene(LoadedScene& scene, PluginLoader& plugins, bool progress_on_terminal) {
  make_directories(scene.output_dir);
  // Temporaries a killed run left behind (it never renamed them); ours do not exist yet.
  remove_stale_temporaries(scene.output_dir);
  g_signal = 0;
  auto old_int = std::signal(SIGINT, on_signal);
  auto old_term = std::signal(SIGTERM, on_signal);
  RunImpl run(scene, plugins, !progress_on_terminal ? RunImpl::Progress::None
                              : ::isatty(2)         ? RunImpl::Progress::Terminal
                                                    : RunImpl::Progress::Plain);
  try {
    run.begin();
    scene.integrator->run(run);
    if (run.stats().stop_reason.empty()) run.stats().stop_reason = "completed";
    run.stats().outcome = classify_stop(run.stats(), int(g_signal));
    run.end(run.stats().outcome == RunOutcome::Finished, /*rethrow=*/true);
  } catch (...) {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    try {
      std::rethrow_exception(std::current_exception());
    } catch (const std::exception& e) {
      run.stats().stop_reason = std::string("failed: ") + e.what();
    } catch (...) {
      run.stats().stop_reason = "failed";
    }
    run.stats().outcome = RunOutcome::Failed;
    run.end(false, /*rethrow=*/false);
    try {
      throw;
    } catch (const std::bad_alloc&) {  // say what did not fit, not just "std::bad_alloc"
      const Model& m = scene.model;
      throw Error("out of memory during the run: the model has " + std::to_string(m.num_nodes()) + " nodes, " +
                  std::to_string(m.num_dofs()) + " DOFs and " + std::to_string(m.num_equations()) +
                  " equations, more than this machine can hold in its matrices and factorization");
    }
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  return run.stats();
}

}  // namespace tendril
