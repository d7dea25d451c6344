#include "energy_observer.hpp"

#include <filesystem>

#include <tendril/output.hpp>
#include <tendril/timers.hpp>

#include "kinetic_energy.hpp"

namespace tendril::analyses {

EnergyObserver::EnergyObserver(const ObserverArgs& args)
    : path_(output_path(args.output_dir, args.params.string("file"))),
      clock_(args.params.real("flush_interval")),
      kinetic_(args.params.boolean("kinetic")) {}

int EnergyObserver::column(const std::string& name) {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return int(i);
  columns_.push_back(name);
  columns_changed_ = true;
  return int(columns_.size()) - 1;
}

void EnergyObserver::observe(const Run& run, const StepInfo& info) {
  ScopedTimer timer(run.output_timers(), "output");
  const System& system = run.system();
  Row row;
  row.step = info.step;
  row.time = info.time;
  row.dt = info.dt;
  row.load_factor = info.load_factor;
  row.newton_iterations = info.newton_iterations;
  for (const auto& [name, value] : system.energy_parts()) {
    int c = column(name);
    if (int(row.parts.size()) <= c) row.parts.resize(c + 1, 0.0);
    row.parts[c] += value;
  }
  row.total = system.energy();
  if (kinetic_) add_kinetic(system.model(), row);
  rows_.push_back(std::move(row));
  if (clock_.due()) flush();
}

// Kinetic columns appear only once something moves: statics (v = 0) gets none.
void EnergyObserver::add_kinetic(const Model& model, Row& row) {
  const auto& v = model.state().v;
  bool moving = false;
  for (double x : v)
    if (x != 0.0) { moving = true; break; }
  if (!moving && kinetic_columns_ == 0) return;
  const StateView view = model.view();
  for (const Body& b : model.bodies()) {
    if (!b.element->has_mass()) continue;
    const double t = moving ? kinetic_energy(*b.element, view) : 0.0;
    const std::string name = b.name + ".kinetic";
    if (t == 0.0 && !has_column(name)) continue;
    if (!has_column(name)) ++kinetic_columns_;
    int c = column(name);
    if (int(row.parts.size()) <= c) row.parts.resize(c + 1, 0.0);
    row.parts[c] += t;
    row.total += t;
  }
}

bool EnergyObserver::has_column(const std::string& name) const {
  for (const auto& c : columns_)
    if (c == name) return true;
  return false;
}

void EnergyObserver::end(const Run& run, bool) {
  ScopedTimer timer(run.output_timers(), "output");
  flush();
}

std::string EnergyObserver::render_row(const Row& r) const {
  std::string s = std::to_string(r.step) + "," + format_double(r.time) + "," + format_double(r.dt) +
                  "," + format_double(r.load_factor) + "," + std::to_string(r.newton_iterations);
  for (std::size_t c = 0; c < columns_.size(); ++c)
    s += "," + format_double(c < r.parts.size() ? r.parts[c] : 0.0);
  s += "," + format_double(r.total) + "\n";
  return s;
}

void EnergyObserver::render_pending() {
  if (columns_changed_) {  // a new column: earlier rows need their 0 entry
    body_.clear();
    rendered_ = 0;
    columns_changed_ = false;
  }
  for (; rendered_ < rows_.size(); ++rendered_) body_ += render_row(rows_[rendered_]);
}

void EnergyObserver::flush() {
  render_pending();
  std::string header = "step,time,dt,load_factor,newton_iterations";
  for (const auto& c : columns_) header += "," + c;
  header += ",total\n";
  clock_.write([&] {
    // Folders are made when writing, not when the scene is loaded (loading writes nothing).
    make_directories(std::filesystem::path(path_).parent_path().string());
    write_file_atomic(path_, header + body_, /*durable=*/false);
  });
}

}  // namespace tendril::analyses
