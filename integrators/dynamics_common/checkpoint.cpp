#include "checkpoint.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <tendril/error.hpp>
#include <tendril/output.hpp>

namespace tendril::dynamics {
namespace {

// One line: "<name> <count> v1 v2 ..." with shortest round-trip doubles.
void put(std::ostringstream& os, const std::string& name, const std::vector<double>& v) {
  os << name << ' ' << v.size();
  for (double x : v) os << ' ' << format_double(x);
  os << '\n';
}

double parse_double(const std::string& tok, const std::string& path) {
  double v = 0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (r.ec != std::errc() || r.ptr != tok.data() + tok.size())
    throw Error("checkpoint " + path + ": '" + tok + "' is not a number");
  return v;
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c, const Model& model) {
  std::ostringstream os;
  os << "tendril-checkpoint 1\n";
  os << "integrator " << c.integrator << '\n';
  os << "layout " << model.num_nodes() << ' ' << model.num_dofs() << ' ' << c.state.history.size() << '\n';
  put(os, "t", {c.state.t});
  put(os, "dt", {c.state.dt});
  put(os, "x", c.state.x);
  put(os, "q", c.state.q);
  put(os, "v", c.state.v);
  put(os, "a", c.state.a);
  for (std::size_t i = 0; i < c.state.history.size(); ++i) put(os, "history", c.state.history[i]);
  // The reference of nodes inserted during the run (growth by injection): the current mesh.
  if (!c.state.X_inserted.empty()) {
    put(os, "X_inserted", c.state.X_inserted);
    put(os, "Q_inserted", c.state.Q_inserted);
  }
  for (const auto& [k, v] : c.scalars) put(os, "scalar:" + k, {v});
  for (const auto& [k, v] : c.vectors) put(os, "vector:" + k, v);
  os << "end\n";
  write_file_atomic(path, os.str());
}

Checkpoint read_checkpoint(const std::string& path, const Model& model) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read checkpoint " + path);
  std::string line, word;
  auto fail = [&](const std::string& why) { return Error("checkpoint " + path + ": " + why); };
  if (!std::getline(in, line) || line != "tendril-checkpoint 1") throw fail("not a tendril checkpoint (version 1)");
  Checkpoint c;
  std::size_t histories = 0;
  int nodes = -1, dofs = -1;
  bool ended = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    ls >> word;
    if (word == "end") { ended = true; break; }
    if (word == "integrator") { ls >> c.integrator; continue; }
    if (word == "layout") {
      ls >> nodes >> dofs >> histories;
      continue;
    }
    std::size_t count = 0;
    if (!(ls >> count)) throw fail("damaged line '" + word + "'");
    std::vector<double> v(count);
    std::string tok;
    for (auto& x : v) {
      if (!(ls >> tok)) throw fail("line '" + word + "' is truncated");
      x = parse_double(tok, path);
    }
    if (word == "t") c.state.t = v.at(0);
    else if (word == "dt") c.state.dt = v.at(0);
    else if (word == "x") c.state.x = std::move(v);
    else if (word == "q") c.state.q = std::move(v);
    else if (word == "v") c.state.v = std::move(v);
    else if (word == "a") c.state.a = std::move(v);
    else if (word == "history") c.state.history.push_back(std::move(v));
    else if (word == "X_inserted") c.state.X_inserted = std::move(v);
    else if (word == "Q_inserted") c.state.Q_inserted = std::move(v);
    else if (word.rfind("scalar:", 0) == 0) c.scalars[word.substr(7)] = v.at(0);
    else if (word.rfind("vector:", 0) == 0) c.vectors[word.substr(7)] = std::move(v);
    else throw fail("unknown entry '" + word + "'");
  }
  if (!ended) throw fail("truncated (no 'end' line)");
  // A layout that grew by inserted nodes (their reference stored) is the scene's plus those;
  // anything else must match the scene.
  const int inserted = int(c.state.X_inserted.size() / 3);
  const int expected_nodes = model.built_num_nodes() + inserted;
  if (nodes != expected_nodes || (inserted == 0 && dofs != model.num_dofs()))
    throw fail("written for " + std::to_string(nodes) + " nodes / " + std::to_string(dofs) + " DOFs, the scene has " +
               std::to_string(model.num_nodes()) + " / " + std::to_string(model.num_dofs()) +
               (inserted ? " and the checkpoint " + std::to_string(inserted) + " inserted nodes" : std::string()));
  const auto n = std::size_t(nodes), d = std::size_t(dofs);
  if (c.state.x.size() != 3 * n || c.state.q.size() != 4 * n || c.state.v.size() != d || c.state.a.size() != d ||
      c.state.history.size() != histories)
    throw fail("array sizes do not match the model");
  for (const auto& [name, v] : c.vectors)  // after the layout check, which says more
    if (v.size() != d) throw fail("'vector:" + name + "' does not have one value per DOF");
  return c;
}

Resumed resume_from_checkpoint(const std::string& path, const std::string& integrator, System& sys) {
  const Checkpoint cp = read_checkpoint(path, sys.model());
  if (cp.integrator != integrator)
    throw Error("resume_from " + path + ": written by the '" + cp.integrator + "' integrator, not " + integrator);
  try {
    sys.restore(cp.state);  // the contributions read their histories (and may refuse them)
  } catch (const Error& e) {
    throw Error("resume_from " + path + ": " + e.what());
  }
  auto get = [&](const char* k, bool required = true) {
    auto it = cp.scalars.find(k);
    if (it == cp.scalars.end()) {
      if (required) throw Error("resume_from " + path + ": no '" + k + "' entry");
      return 0.0;
    }
    return it->second;
  };
  Resumed r;
  r.h_next = get("h_next");
  r.steps = int(get("steps"));
  r.work_external = get("work_external");
  r.work_damping = get("work_damping");
  r.damping_mass = get("damping_mass");
  r.solver_ldlt = get("solver_ldlt", false) != 0.0;
  if (auto it = cp.vectors.find("pseudo_acceleration"); it != cp.vectors.end()) r.pseudo_acceleration = it->second;
  r.last_iterations = int(get("last_iterations", false));
  r.last_residual = get("last_residual", false);
  r.last_error = get("last_error", false);
  r.after_rejection = get("after_rejection", false) != 0.0;
  return r;
}

PeriodicCheckpoints::PeriodicCheckpoints(const std::string& output_dir, const std::string& checkpoint_file, bool enabled,
                                         int every_steps, double every_minutes, int keep)
    : dir_(output_dir), enabled_(enabled && !output_dir.empty() && (every_steps > 0 || every_minutes > 0)),
      every_steps_(every_steps), keep_(std::max(keep, 1)), every_seconds_(60.0 * every_minutes),
      last_(std::chrono::steady_clock::now()) {
  const std::size_t dot = checkpoint_file.rfind('.');
  stem_ = dot == std::string::npos || dot == 0 ? checkpoint_file : checkpoint_file.substr(0, dot);
  ext_ = dot == std::string::npos || dot == 0 ? "" : checkpoint_file.substr(dot);
}

bool PeriodicCheckpoints::due(int steps) const {
  if (!enabled_ || steps <= 0) return false;
  if (every_steps_ > 0 && steps % every_steps_ == 0) return true;
  return every_seconds_ > 0 &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= every_seconds_;
}

std::string PeriodicCheckpoints::path_for(int steps) const {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%06d", steps);
  return dir_ + "/" + stem_ + "." + digits + ext_;
}

void PeriodicCheckpoints::write(const Checkpoint& c, const Model& model, int steps) {
  write_checkpoint(path_for(steps), c, model);
  last_ = std::chrono::steady_clock::now();
  // Keep the newest `keep`: by step number, over every <stem>.<digits><ext> in the folder.
  std::vector<std::pair<long long, std::filesystem::path>> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= stem_.size() + 1 + ext_.size() || name.compare(0, stem_.size() + 1, stem_ + ".") != 0 ||
        name.compare(name.size() - ext_.size(), ext_.size(), ext_) != 0)
      continue;
    const std::string mid = name.substr(stem_.size() + 1, name.size() - stem_.size() - 1 - ext_.size());
    if (mid.empty() || mid.size() > 12 || mid.find_first_not_of("0123456789") != std::string::npos) continue;
    found.emplace_back(std::stoll(mid), entry.path());
  }
  std::sort(found.begin(), found.end());
  for (std::size_t i = 0; i + std::size_t(keep_) < found.size(); ++i) std::filesystem::remove(found[i].second, ec);
}

}  // namespace tendril::dynamics
