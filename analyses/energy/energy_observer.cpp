#include "energy_observer.hpp"

#include <cstdlib>
#include <filesystem>

#include <tendril/output.hpp>
#include <tendril/timers.hpp>

#include "kinetic_energy.hpp"

namespace tendril::analyses {

EnergyObserver::EnergyObserver(const ObserverArgs& args)
    : path_(output_path(args.output_dir, args.params.string("file"), args.params.where("file"))),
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
  if (!started_) {
    started_ = true;
    if (info.first_step > 0) keep_history(info.first_step);
  }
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

void EnergyObserver::keep_history(int before_step) {
  const CsvRows old = read_rows_before(path_, before_step);
  const std::size_t n = old.columns.size();
  if (n < 6 || old.columns[1] != "time" || old.columns[n - 1] != "total") return;
  std::vector<int> cols;
  for (std::size_t c = 5; c + 1 < n; ++c) {
    if (old.columns[c].size() > 8 && old.columns[c].compare(old.columns[c].size() - 8, 8, ".kinetic") == 0 && !has_column(old.columns[c]))
      ++kinetic_columns_;
    cols.push_back(column(old.columns[c]));
  }
  for (const auto& f : old.rows) {
    Row r;
    r.step = std::stoi(f[0]);
    r.time = std::strtod(f[1].c_str(), nullptr);
    r.dt = std::strtod(f[2].c_str(), nullptr);
    r.load_factor = std::strtod(f[3].c_str(), nullptr);
    r.newton_iterations = std::atoi(f[4].c_str());
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (int(r.parts.size()) <= cols[c]) r.parts.resize(cols[c] + 1, 0.0);
      r.parts[cols[c]] = std::strtod(f[5 + c].c_str(), nullptr);
    }
    r.total = std::strtod(f[n - 1].c_str(), nullptr);
    rows_.push_back(std::move(r));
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
