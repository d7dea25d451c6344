// Assembly: every contribution's coupling groups are mapped once to positions in the upper
// triangle of the sparse tangent (the scatter map), so each Newton iteration only adds local
// blocks into fixed slots. The pattern and the map are rebuilt only when some contribution's
// topology_version() changes (a contact pair appears or disappears).
#include "tendril/system.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "tendril/error.hpp"
#include "tendril/so3.hpp"

namespace tendril {

// Scatter map of one contribution for one coupling topology.
struct ContributionMap {
  std::uint64_t version = ~std::uint64_t(0);
  std::vector<int> group_dof_offset;  // per group, start in `dof`
  std::vector<int> dof;               // global DOF per local entry
  // Per group, the local entries (i * m + j) that are added and their CSC positions: only
  // upper-triangle entries of free equations, so the scatter loop has no branch (a branch on
  // every local entry mispredicts about half the time: the local and equation orders differ).
  std::vector<long> group_entry_offset;  // per group, start in `local` / `pos`
  std::vector<int> local;
  std::vector<int> pos;
};

struct System::Assembly {
  std::vector<ContributionMap> maps;
  std::vector<std::uint64_t> versions;
};

namespace {

class ScatterSink final : public LocalSink {
 public:
  ScatterSink(const ContributionMap& map, double* g_all, double* K, double* energy, EvalRequest req)
      : map_(map), g_(g_all), K_(K), energy_(energy) {
    request_ = req;
  }
  void add(int group, const double* f, const double* K) override {
    const int d0 = map_.group_dof_offset[group];
    const int m = map_.group_dof_offset[group + 1] - d0;
    if (f && g_) {
      const int* dof = map_.dof.data() + d0;
      for (int i = 0; i < m; ++i) g_[dof[i]] += f[i];
    }
    if (K && K_) {
      const long e0 = map_.group_entry_offset[group], e1 = map_.group_entry_offset[group + 1];
      const int* local = map_.local.data();
      const int* pos = map_.pos.data();
      for (long e = e0; e < e1; ++e) K_[pos[e]] += K[local[e]];
    }
  }
  void add_energy(int part, double value) override {
    std::lock_guard<std::mutex> lock(mutex_);
    energy_[part] += value;
  }

 private:
  const ContributionMap& map_;
  double* g_;
  double* K_;
  double* energy_;
  std::mutex mutex_;
};

}  // namespace

System::System(Model& model, Timers& timers) : model_(model), timers_(timers), assembly_(std::make_unique<Assembly>()) {
  g_.assign(model_.num_equations(), 0.0);
  f_ext_.assign(model_.num_equations(), 0.0);
  g_all_.assign(model_.num_dofs(), 0.0);
  set_time(model_.state().t);
}

System::~System() = default;

void System::rebuild_pattern() {
  const auto contribs = model_.contributions();
  const int n = model_.num_equations();
  auto& maps = assembly_->maps;
  maps.assign(contribs.size(), {});
  std::vector<std::vector<int>> cols(n);
  for (int e = 0; e < n; ++e) cols[e].push_back(e);  // every equation keeps its diagonal
  // Local DOF lists of every group.
  for (std::size_t c = 0; c < contribs.size(); ++c) {
    const CouplingList& cl = contribs[c]->couplings();
    auto& map = maps[c];
    map.version = contribs[c]->topology_version();
    map.group_dof_offset.assign(1, 0);
    for (int g = 0; g < cl.size(); ++g) {
      const int* nodes = cl.group(g);
      for (int a = 0; a < cl.group_size(g); ++a) {
        const int node = nodes[a];
        if (node < 0 || node >= model_.num_nodes())
          throw Error("a contribution couples node " + std::to_string(node) + ", which is outside the model");
        const int f = model_.node_first_dof(node);
        for (int k = 0; k < model_.node_dofs(node); ++k) map.dof.push_back(f + k);
      }
      const int m = int(map.dof.size()) - map.group_dof_offset.back();
      map.group_dof_offset.push_back(int(map.dof.size()));
      const int* dof = map.dof.data() + map.group_dof_offset[g];
      for (int i = 0; i < m; ++i) {
        const int I = model_.equation(dof[i]);
        if (I < 0) continue;
        for (int j = 0; j < m; ++j) {
          const int J = model_.equation(dof[j]);
          if (J >= I) cols[J].push_back(I);
        }
      }
    }
  }
  K_ = SparseMatrix{};
  K_.n = n;
  K_.col_ptr.assign(n + 1, 0);
  for (int j = 0; j < n; ++j) {
    auto& c = cols[j];
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    K_.col_ptr[j + 1] = K_.col_ptr[j] + int(c.size());
  }
  K_.row.reserve(K_.col_ptr[n]);
  for (int j = 0; j < n; ++j) K_.row.insert(K_.row.end(), cols[j].begin(), cols[j].end());
  K_.value.assign(K_.row.size(), 0.0);
  K_.pattern_id = ++pattern_rebuilds_;
  // Scatter entries: local (i, j) -> upper-triangle slot of (min, max); the mirrored local
  // entry is left out so symmetric blocks are added once.
  for (std::size_t c = 0; c < contribs.size(); ++c) {
    auto& map = maps[c];
    const int groups = int(map.group_dof_offset.size()) - 1;
    map.group_entry_offset.assign(1, 0);
    map.local.clear();
    map.pos.clear();
    for (int g = 0; g < groups; ++g) {
      const int d0 = map.group_dof_offset[g];
      const int m = map.group_dof_offset[g + 1] - d0;
      for (int i = 0; i < m; ++i) {
        const int I = model_.equation(map.dof[d0 + i]);
        if (I < 0) continue;
        for (int j = 0; j < m; ++j) {
          const int J = model_.equation(map.dof[d0 + j]);
          if (J < 0) continue;
          // Upper triangle only: the mirrored local entry (I > J) is the same number. A node
          // listed twice in a group maps several local entries onto one slot, all added.
          if (I <= J) {
            map.local.push_back(i * m + j);
            map.pos.push_back(K_.find(I, J));
          }
        }
      }
      map.group_entry_offset.push_back(long(map.pos.size()));
    }
  }
  M_ = K_;
  M_.set_zero();
  work_ = K_;
  assembly_->versions.clear();
  for (auto* c : contribs) assembly_->versions.push_back(c->topology_version());
}

void System::evaluate(bool with_tangent) {
  const auto contribs = model_.contributions();
  {
    ScopedTimer t(timers_, "contact");
    const StateView v = model_.view();
    for (auto& i : model_.interactions()) i.model->update(v);
  }
  ScopedTimer t(timers_, "assembly");
  bool stale = assembly_->versions.size() != contribs.size();
  for (std::size_t c = 0; !stale && c < contribs.size(); ++c) stale = contribs[c]->topology_version() != assembly_->versions[c];
  if (stale) rebuild_pattern();

  std::fill(g_all_.begin(), g_all_.end(), 0.0);
  if (with_tangent) K_.set_zero();
  energy_parts_.clear();
  const StateView view = model_.view();
  const auto& bodies = model_.bodies();
  const auto& inters = model_.interactions();
  for (std::size_t c = 0; c < contribs.size(); ++c) {
    const auto parts = contribs[c]->energy_parts();
    std::vector<double> e(parts.size(), 0.0);
    EvalRequest req;
    req.energy = true;
    req.force = true;
    req.tangent = with_tangent;
    ScatterSink sink(assembly_->maps[c], g_all_.data(), with_tangent ? K_.value.data() : nullptr, e.data(), req);
    contribs[c]->evaluate(view, sink);
    const std::string& owner = c < bodies.size() ? bodies[c].name : inters[c - bodies.size()].name;
    for (std::size_t p = 0; p < parts.size(); ++p) energy_parts_.emplace_back(owner + "." + parts[p], e[p]);
  }
  for (int e = 0; e < model_.num_equations(); ++e) g_[e] = g_all_[model_.equation_dof(e)];
  for (double v : g_)
    if (!std::isfinite(v)) throw Error("internal force is not finite (NaN or Inf) at t = " + std::to_string(time()));
}

double System::energy() const {
  double s = 0;
  for (const auto& [n, v] : energy_parts_) s += v;
  return s;
}

bool System::has_mass() const {
  for (const auto& b : model_.bodies())
    if (b.element->has_mass()) return true;
  return false;
}

const SparseMatrix& System::mass() {
  if (assembly_->versions.empty()) rebuild_pattern();
  // Reassembled on every call: a beam's rotary inertia follows its current triads and growth
  // changes masses, so a cached matrix would go stale.
  ScopedTimer t(timers_, "assembly");
  M_ = K_;
  M_.set_zero();
  const StateView view = model_.view();
  EvalRequest req;
  req.energy = false;
  req.force = false;
  req.tangent = true;
  for (std::size_t b = 0; b < model_.bodies().size(); ++b) {
    auto& el = *model_.bodies()[b].element;
    if (!el.has_mass()) continue;
    double dummy = 0;
    ScatterSink sink(assembly_->maps[b], nullptr, M_.value.data(), &dummy, req);
    el.mass(view, sink);
  }
  return M_;
}

void System::set_time(double t) {
  // Prescribed rotations are applied as increments since the current time, so they compose
  // with free rotational DOFs of the same node.
  const double t_old = model_.state().t;
  auto& st = model_.state();
  const auto& X = model_.reference_positions();
  std::vector<so3::Vec3> dtheta;  // per node with prescribed rotations
  std::vector<int> rot_nodes;
  for (const auto& c : model_.constraints()) {
    const int node = model_.dof_node(c.dof);
    const int local = c.dof - model_.node_first_dof(node);
    if (local < 3) {
      st.x[3 * node + local] = X[3 * node + local] + (c.value ? c.value->value(t) : 0.0);
    } else if (c.value) {
      auto it = std::find(rot_nodes.begin(), rot_nodes.end(), node);
      if (it == rot_nodes.end()) {
        rot_nodes.push_back(node);
        dtheta.push_back({0, 0, 0});
        it = rot_nodes.end() - 1;
      }
      dtheta[it - rot_nodes.begin()][local - 3] += c.value->value(t) - c.value->value(t_old);
    }
  }
  for (std::size_t k = 0; k < rot_nodes.size(); ++k) {
    double* q = st.q.data() + 4 * rot_nodes[k];
    const auto qn = so3::spatial_update({q[0], q[1], q[2], q[3]}, dtheta[k]);
    std::copy(qn.begin(), qn.end(), q);
  }
  st.t = t;
  std::fill(f_ext_.begin(), f_ext_.end(), 0.0);
  for (const auto& l : model_.loads()) {
    const int e = model_.equation(l.dof);
    if (e >= 0) f_ext_[e] += l.magnitude * (l.scale ? l.scale->value(t) : 1.0);
  }
}

std::vector<double> System::external_force_rate() const {
  std::vector<double> r(model_.num_equations(), 0.0);
  for (const auto& l : model_.loads()) {
    const int e = model_.equation(l.dof);
    if (e >= 0) r[e] += l.magnitude * (l.scale ? l.scale->derivative(time()) : 0.0);
  }
  return r;
}

std::vector<double> System::residual() const {
  std::vector<double> r(f_ext_.size());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = f_ext_[i] - g_[i];
  return r;
}

void System::apply_increment(const std::vector<double>& dq, double s) {
  if (int(dq.size()) != model_.num_equations()) throw Error("apply_increment: wrong vector size");
  auto& st = model_.state();
  for (int node = 0; node < model_.num_nodes(); ++node) {
    const int f = model_.node_first_dof(node);
    for (int k = 0; k < 3; ++k) {
      const int e = model_.equation(f + k);
      if (e >= 0) st.x[3 * node + k] += s * dq[e];
    }
    if (model_.node_dofs(node) == 6) {
      so3::Vec3 th{0, 0, 0};
      bool any = false;
      for (int k = 0; k < 3; ++k) {
        const int e = model_.equation(f + 3 + k);
        if (e >= 0) { th[k] = s * dq[e]; any = true; }
      }
      if (any) {
        double* q = st.q.data() + 4 * node;
        const auto qn = so3::spatial_update({q[0], q[1], q[2], q[3]}, th);
        std::copy(qn.begin(), qn.end(), q);
      }
    }
  }
}

State System::save() const {
  State s = model_.state();
  const auto contribs = model_.contributions();
  s.history.resize(contribs.size());
  for (std::size_t c = 0; c < contribs.size(); ++c) s.history[c] = contribs[c]->save_history();
  return s;
}

void System::restore(const State& s) {
  model_.state() = s;
  const auto contribs = model_.contributions();
  for (std::size_t c = 0; c < contribs.size() && c < s.history.size(); ++c)
    if (!s.history[c].empty()) contribs[c]->load_history(s.history[c]);
  set_time(s.t);
}

void System::prepare_step() {
  const StateView v = model_.view();
  for (auto* c : model_.contributions()) c->prepare(v);
}
void System::commit_step() {
  const StateView v = model_.view();
  for (auto* c : model_.contributions()) c->commit(v);
}
void System::rollback_step() {
  for (auto* c : model_.contributions()) c->rollback();
}

FactorResult System::factorize(const SparseMatrix& A) {
  ScopedTimer t(timers_, "factorization");
  return solver_.factorize(A);
}

void System::solve(const std::vector<double>& b, std::vector<double>& x) {
  ScopedTimer t(timers_, "solve");
  x.resize(b.size());
  solver_.solve(b.data(), x.data());
}

}  // namespace tendril
