// Ties (linear multi-point constraints) at Model::finalize(): checks, DOF indices, and the
// substitution of chains, so that System only ever sees slaves written in non-slave DOFs.
#include <algorithm>
#include <cmath>
#include <utility>

#include "tendril/model.hpp"

namespace tendril {

namespace {

// Message prefix: the tie's scene location, or nothing for ties built in code.
[[noreturn]] void refuse(const Tie& t, const std::string& what) {
  if (t.where.file.empty() && t.where.key.empty()) throw Error("tie: " + what);
  throw InputError(t.where, what);
}

}  // namespace

void Model::resolve_ties() {
  resolved_ties_.clear();
  slave_tie_.clear();
  if (ties_.empty()) return;  // a model without ties pays nothing
  const int n = num_nodes();
  auto dof_of = [&](const Tie& t, const TieTerm& term, const char* role) {
    if (term.node < 0 || term.node >= n)
      refuse(t, std::string(role) + " node " + std::to_string(term.node) + " is outside the model");
    if (term.component < 0 || term.component > 2)
      refuse(t, std::string(role) + " component " + std::to_string(term.component) +
                    ": ties act on translations only (ux, uy, uz); rotations are updated multiplicatively");
    if (!std::isfinite(term.weight)) refuse(t, std::string(role) + " weight is not finite");
    return node_first_dof_[term.node] + term.component;
  };

  // Slave DOFs: each tied once, never fixed or prescribed.
  slave_tie_.assign(num_dofs_, -1);
  std::vector<int> slave(ties_.size());
  for (std::size_t i = 0; i < ties_.size(); ++i) {
    const Tie& t = ties_[i];
    const int s = slave[i] = dof_of(t, t.slave, "slave");
    if (t.masters.empty()) refuse(t, dof_name(s) + ": a tie needs at least one master (use prescribe for a given motion)");
    if (slave_tie_[s] >= 0)
      refuse(t, dof_name(s) + " is the slave of two ties (the other: " + ties_[slave_tie_[s]].where.str() + ")");
    if (equation_[s] < 0)
      refuse(t, dof_name(s) + " is both the slave of a tie and fixed or prescribed; hold its masters instead");
    slave_tie_[s] = int(i);
  }
  std::vector<std::vector<std::pair<int, double>>> direct(ties_.size());
  for (std::size_t i = 0; i < ties_.size(); ++i)
    for (const auto& m : ties_[i].masters) direct[i].emplace_back(dof_of(ties_[i], m, "master"), m.weight);

  // Substitute chains depth first (explicit stack: chains may be long), refusing cycles.
  std::vector<char> state(ties_.size(), 0);  // 0 new, 1 on the stack, 2 resolved
  std::vector<ResolvedTie> done(ties_.size());
  for (std::size_t root = 0; root < ties_.size(); ++root) {
    if (state[root]) continue;
    std::vector<std::pair<int, std::size_t>> stack{{int(root), 0}};  // (tie, next master)
    state[root] = 1;
    while (!stack.empty()) {
      auto& [t, next] = stack.back();
      if (next < direct[t].size()) {
        const int m = direct[t][next++].first;
        const int u = slave_tie_[m];
        if (u < 0 || state[u] == 2) continue;
        if (state[u] == 1) {
          std::string cycle = dof_name(m);
          for (auto it = stack.rbegin(); it != stack.rend() && it->first != u; ++it) cycle = dof_name(slave[it->first]) + " -> " + cycle;
          refuse(ties_[u], "ties form a cycle: " + dof_name(m) + " -> " + cycle);
        }
        state[u] = 1;
        stack.push_back({u, 0});
        continue;
      }
      // All masters of t are resolved or plain: expand, merge repeated DOFs, drop zeros.
      ResolvedTie r;
      r.slave = slave[t];
      if (ties_[t].offset) r.offsets.emplace_back(1.0, ties_[t].offset);
      for (const auto& [d, w] : direct[t]) {
        const int u = slave_tie_[d];
        if (u < 0) {
          r.masters.emplace_back(d, w);
          continue;
        }
        for (const auto& [d2, w2] : done[u].masters) r.masters.emplace_back(d2, w * w2);
        for (const auto& [c, f] : done[u].offsets) r.offsets.emplace_back(w * c, f);
      }
      std::sort(r.masters.begin(), r.masters.end());
      std::vector<std::pair<int, double>> merged;
      for (const auto& [d, w] : r.masters) {
        if (!merged.empty() && merged.back().first == d) merged.back().second += w;
        else merged.emplace_back(d, w);
      }
      merged.erase(std::remove_if(merged.begin(), merged.end(), [](const auto& e) { return e.second == 0.0; }), merged.end());
      r.masters = std::move(merged);
      done[t] = std::move(r);
      state[t] = 2;
      stack.pop_back();
    }
  }
  resolved_ties_ = std::move(done);
  for (const auto& r : resolved_ties_) equation_[r.slave] = -1;
}

}  // namespace tendril
