// Assembly: every contribution's coupling groups are mapped once to positions in the sparse
// tangent (the scatter map), so each Newton iteration only adds local blocks into fixed slots.
// The tangent is its upper triangle (symmetric blocks, the default) or, when full_pattern(),
// both triangles with every local entry scattered. The pattern and the map are rebuilt only
// when some contribution's topology_version() changes (a contact pair appears or disappears)
// or the storage the solver needs changes. Models without ties take the faster builder of
// untied_pattern.cpp (the same pattern and maps), models with ties the general one below.
#include "tendril/system.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "tendril/error.hpp"
#include "tendril/so3.hpp"
#include "scatter_map.hpp"

namespace tendril {

struct System::Assembly {
  std::vector<ContributionMap> maps;
  std::vector<std::uint64_t> versions;
  // Per resolved tie: its free masters as (equation, weight), CSR (empty without ties).
  std::vector<int> tie_begin, tie_eq;
  std::vector<double> tie_w;
};

namespace {

class ScatterSink final : public LocalSink {
 public:
  ScatterSink(ContributionMap& map, double* g_all, double* K, double* energy, EvalRequest req)
      : map_(map), g_(g_all), K_(K), energy_(energy) {
    request_ = req;
    if (K_ && !map_.tied_slot.empty()) tied_value_.assign(map_.tied_slot.size(), 0.0);
  }
  // Forces go to DOFs (slaves included; System moves those to the masters afterwards).
  void add(int group, const double* f, const double* K) override {
    const int d0 = map_.group_dof_offset[group];
    const int m = map_.group_dof_offset[group + 1] - d0;
    if (f && g_) {
      const int* dof = map_.dof.data() + d0;
      for (int i = 0; i < m; ++i) g_[dof[i]] += f[i];
    }
    if (K && K_) {
      const int tied = map_.group_tied.empty() ? -1 : map_.group_tied[group];
      if (map_.lazy) {
        std::lock_guard<std::mutex> lock(*map_.lock);  // the runs may grow in another thread's add
        const auto [begin, end] = map_.lazy_group(group);
        add_runs(begin, end, K, m);
      } else if (tied < 0) {
        add_runs(map_.group_run_offset[group], map_.group_run_offset[group + 1], K, m);
      } else {
        std::lock_guard<std::mutex> lock(tied_mutex_);
        for (long e = map_.tied_begin[tied]; e < map_.tied_begin[tied + 1]; ++e)
          tied_value_[map_.tied_c[e]] += map_.tied_w[e] * K[map_.tied_k[e]];
      }
    }
  }
  void add_energy(int part, double value) override {
    std::lock_guard<std::mutex> lock(mutex_);
    energy_[part] += value;
  }
  void add_runs(long begin, long end, const double* K, int m) {
    for (long r = begin; r < end; ++r) {
      const ContributionMap::Run& run = map_.runs[r];
      double* to = K_ + run.pos;
      const double* from = K + run.local;
      for (int k = 0; k < run.len; ++k) to[k] += from[std::size_t(k) * m];
    }
  }
  // After the contribution's evaluate (or mass) returned: the tied groups' matrix entries.
  void flush() {
    for (std::size_t c = 0; c < tied_value_.size(); ++c) K_[map_.tied_slot[c]] += tied_value_[c];
  }

 private:
  ContributionMap& map_;
  double* g_;
  double* K_;
  double* energy_;
  std::mutex mutex_, tied_mutex_;
  std::vector<double> tied_value_;
};

}  // namespace

System::System(Model& model, Timers& timers)
    : model_(model), timers_(timers), solver_(model.linear_solver()), assembly_(std::make_unique<Assembly>()) {
  if (!model_.resolved_ties().empty()) {
    auto& a = *assembly_;
    a.tie_begin.assign(1, 0);
    for (const auto& t : model_.resolved_ties()) {
      for (const auto& [d, w] : t.masters)
        if (model_.equation(d) >= 0) {
          a.tie_eq.push_back(model_.equation(d));
          a.tie_w.push_back(w);
        }
      a.tie_begin.push_back(int(a.tie_eq.size()));
    }
  }
  g_.assign(model_.num_equations(), 0.0);
  f_ext_.assign(model_.num_equations(), 0.0);
  g_all_.assign(model_.num_dofs(), 0.0);
  set_time(model_.state().t);
}

System::~System() = default;

// The equations a DOF's value enters, with weights: itself (free), none (constrained), or a
// tie's free masters (slave). This is the column of T for that DOF.
void System::equation_terms(int dof, std::vector<std::pair<int, double>>& out) const {
  out.clear();
  const int e = model_.equation(dof);
  if (e >= 0) {
    out.emplace_back(e, 1.0);
    return;
  }
  const int t = model_.slave_tie(dof);
  if (t < 0) return;
  for (int k = assembly_->tie_begin[t]; k < assembly_->tie_begin[t + 1]; ++k) out.emplace_back(assembly_->tie_eq[k], assembly_->tie_w[k]);
}

void System::rebuild_pattern() {
  const auto contribs = model_.contributions();
  if (model_.resolved_ties().empty()) {
    // An interaction's groups (a contact model's candidates) are mapped when they first add a
    // block: most candidates never touch. The bodies' groups all add, and their elements may
    // add from several threads, so they are mapped here.
    std::vector<bool> lazy(contribs.size(), false);
    for (std::size_t c = model_.bodies().size(); c < contribs.size(); ++c) lazy[c] = true;
    build_untied_pattern(model_, contribs, full_pattern(), K_, assembly_->maps, lazy);
    K_.pattern_id = ++pattern_rebuilds_;
  } else {
    // The general builder: ties map a slave's entries to its masters' equations.
    const int n = model_.num_equations();
    const bool full = full_pattern();  // both triangles: every local entry has its own slot
    auto& maps = assembly_->maps;
    maps.assign(contribs.size(), {});
    std::vector<std::vector<int>> cols(n);
    for (int e = 0; e < n; ++e) cols[e].push_back(e);  // every equation keeps its diagonal
    // Which nodes each node is coupled with by plain groups (a group couples every DOF of its
    // nodes, so that part of the pattern follows from node pairs: far fewer than DOF pairs).
    const int num_nodes = model_.num_nodes();
    std::vector<std::vector<int>> coupled(num_nodes);
    std::vector<std::vector<std::pair<int, double>>> terms;  // per local DOF of a tied group
    auto group_terms = [&](const int* dof, int m) {
      terms.resize(m);
      for (int i = 0; i < m; ++i) equation_terms(dof[i], terms[i]);
    };
    // Local DOF lists of every group.
    for (std::size_t c = 0; c < contribs.size(); ++c) {
      const CouplingList& cl = contribs[c]->couplings();
      auto& map = maps[c];
      map.version = contribs[c]->topology_version();
      map.group_dof_offset.assign(1, 0);
      map.group_tied.assign(cl.size(), -1);
      for (int g = 0; g < cl.size(); ++g) {
        const int* nodes = cl.group(g);
        const int size = cl.group_size(g);
        for (int a = 0; a < size; ++a) {
          const int node = nodes[a];
          if (node < 0 || node >= num_nodes)
            throw Error("a contribution couples node " + std::to_string(node) + ", which is outside the model");
          const int f = model_.node_first_dof(node);
          for (int k = 0; k < model_.node_dofs(node); ++k) map.dof.push_back(f + k);
        }
        const int m = int(map.dof.size()) - map.group_dof_offset.back();
        map.group_dof_offset.push_back(int(map.dof.size()));
        const int* dof = map.dof.data() + map.group_dof_offset[g];
        bool tied = false;
        for (int i = 0; i < m && !tied; ++i) tied = model_.slave_tie(dof[i]) >= 0;
        if (tied) {
          map.group_tied[g] = 0;  // numbered below, once the pattern exists
          group_terms(dof, m);
          for (int i = 0; i < m; ++i)
            for (int j = 0; j < m; ++j)
              for (const auto& [I, wi] : terms[i])
                for (const auto& [J, wj] : terms[j])
                  if (full || J >= I) cols[J].push_back(I);
          continue;
        }
        for (int a = 0; a < size; ++a) coupled[nodes[a]].insert(coupled[nodes[a]].end(), nodes, nodes + size);
      }
    }
    // Column J (a DOF of node b) holds every equation I (I <= J unless full) of the nodes
    // coupled with b.
    for (int b = 0; b < num_nodes; ++b) {
      auto& nb = coupled[b];
      std::sort(nb.begin(), nb.end());
      nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
      const int fb = model_.node_first_dof(b);
      for (int kb = 0; kb < model_.node_dofs(b); ++kb) {
        const int J = model_.equation(fb + kb);
        if (J < 0) continue;
        for (int a : nb) {
          const int fa = model_.node_first_dof(a);
          for (int ka = 0; ka < model_.node_dofs(a); ++ka) {
            const int I = model_.equation(fa + ka);
            if (I >= 0 && (full || I <= J)) cols[J].push_back(I);
          }
        }
      }
      std::vector<int>().swap(nb);
    }
    K_ = SparseMatrix{};
    K_.n = n;
    K_.storage = full ? SparseMatrix::Storage::Full : SparseMatrix::Storage::Upper;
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
    // Scatter entries. Upper: local (i, j) -> the slot of (min, max), the mirrored local entry
    // left out so symmetric blocks are added once. Full: local (i, j) -> (I, J), every entry.
    for (std::size_t c = 0; c < contribs.size(); ++c) {
      auto& map = maps[c];
      const int groups = int(map.group_dof_offset.size()) - 1;
      map.group_run_offset.assign(1, 0);
      std::vector<std::pair<int, int>> rows;  // (equation, local index) of a group, by equation
      std::vector<int> compact;  // CSC position -> index into tied_slot (tied contributions only)
      for (int g = 0; g < groups; ++g) {
        const int d0 = map.group_dof_offset[g];
        const int m = map.group_dof_offset[g + 1] - d0;
        if (!map.group_tied.empty() && map.group_tied[g] >= 0) {
          // T^T K T: local (i, j) adds w_i w_j K_ij to every (I, J) of the two DOFs' equation
          // terms; unless full, only I <= J is kept, the rest is the same number mirrored.
          if (compact.empty()) compact.assign(K_.value.size(), -1);
          if (map.tied_begin.empty()) map.tied_begin.push_back(0);
          map.group_tied[g] = int(map.tied_begin.size()) - 1;
          group_terms(map.dof.data() + d0, m);
          for (int i = 0; i < m; ++i)
            for (int j = 0; j < m; ++j)
              for (const auto& [I, wi] : terms[i])
                for (const auto& [J, wj] : terms[j]) {
                  if (!full && I > J) continue;
                  const int p = K_.find(I, J);
                  if (compact[p] < 0) {
                    compact[p] = int(map.tied_slot.size());
                    map.tied_slot.push_back(p);
                  }
                  map.tied_k.push_back(i * m + j);
                  map.tied_c.push_back(compact[p]);
                  map.tied_w.push_back(wi * wj);
                }
          map.tied_begin.push_back(long(map.tied_k.size()));
          map.group_run_offset.push_back(long(map.runs.size()));
          continue;
        }
        rows.clear();
        for (int i = 0; i < m; ++i)
          if (const int I = model_.equation(map.dof[d0 + i]); I >= 0) rows.push_back({I, i});
        std::sort(rows.begin(), rows.end());
        bool open = false;  // the group has a run
        for (int j = 0; j < m; ++j) {
          const int J = model_.equation(map.dof[d0 + j]);
          if (J < 0) continue;
          // Upper triangle only (unless full): the mirrored local entry (I > J) is the same
          // number. The group's rows are found by one walk down the sorted column. A node listed
          // twice in a group maps several local entries onto one slot, all added.
          int p = K_.col_ptr[J];
          for (const auto& [I, i] : rows) {
            if (!full && I > J) break;
            while (K_.row[p] < I) ++p;
            map.add_entry(i * m + j, p, m, open);
          }
        }
        map.group_run_offset.push_back(long(map.runs.size()));
      }
    }
  }
  // The mass matrix takes the pattern when first used (mass() copies it): one copy of ~10^7
  // entries per rebuild less, which the integrators (Inertia) never use.
  M_ = SparseMatrix{};
  work_ = K_;
  assembly_->versions.clear();
  for (auto* c : contribs) assembly_->versions.push_back(c->topology_version());
}

bool System::full_pattern() const {
  if (solver_.kind() == Factorization::LU) return true;
  for (const Contribution* c : model_.contributions())
    if (!c->symmetric_tangent()) return true;
  return false;
}

bool System::pattern_stale() const {
  const auto contribs = model_.contributions();
  if (assembly_->versions.size() != contribs.size()) return true;
  if (K_.full() != full_pattern()) return true;
  for (std::size_t c = 0; c < contribs.size(); ++c)
    if (contribs[c]->topology_version() != assembly_->versions[c]) return true;
  return false;
}

void System::search(const double* sweep_to, bool opens_step) {
  {
    ScopedTimer t(timers_, "contact");
    StepContext ctx;
    ctx.t0 = model_.state().t;
    ctx.sweep_to = sweep_to;
    ctx.opens_step = opens_step;
    ctx.dt = opens_step ? step_dt_ : 0.0;
    const StateView v = model_.view();
    for (auto* c : model_.contributions()) c->begin_step(v, ctx);
    ++searches_;
    searched_ = true;
  }
  if (pattern_stale()) {
    ScopedTimer t(timers_, "assembly");
    rebuild_pattern();
  }
}

void System::evaluate(bool with_tangent) {
  const auto contribs = model_.contributions();
  if (!in_step_ && !searched_) search(nullptr, false);
  ScopedTimer t(timers_, "assembly");
  if (pattern_stale()) {
    if (in_step_)
      for (std::size_t c = 0; c < contribs.size(); ++c)
        if (c < assembly_->versions.size() && contribs[c]->topology_version() != assembly_->versions[c])
          throw Error("contribution " + std::to_string(c) +
                      " changed its couplings during an evaluation; only begin_step() may (contribution.hpp)");
    rebuild_pattern();
  }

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
    sink.flush();
    const std::string& owner = c < bodies.size() ? bodies[c].name : inters[c - bodies.size()].name;
    for (std::size_t p = 0; p < parts.size(); ++p) energy_parts_.emplace_back(owner + "." + parts[p], e[p]);
  }
  // Slaves' forces go to their masters (T^T g), fixed masters included: those are reactions.
  for (const auto& t : model_.resolved_ties()) {
    for (const auto& [d, w] : t.masters) g_all_[d] += w * g_all_[t.slave];
    g_all_[t.slave] = 0.0;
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
    sink.flush();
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
  update_slaves();  // after the prescribed masters moved
  std::fill(f_ext_.begin(), f_ext_.end(), 0.0);
  std::vector<std::pair<int, double>> terms;
  for (const auto& l : model_.loads()) {
    equation_terms(l.dof, terms);  // a load on a slave goes to its masters
    for (const auto& [e, w] : terms) f_ext_[e] += w * l.magnitude * (l.scale ? l.scale->value(t) : 1.0);
  }
}

void System::update_slaves() {
  // u_slave = sum w u_master + offsets(t), from the masters' current positions (no drift).
  auto& st = model_.state();
  const auto& X = model_.reference_positions();
  auto u = [&](int dof) {
    const int node = model_.dof_node(dof), k = dof - model_.node_first_dof(node);
    return st.x[3 * node + k] - X[3 * node + k];
  };
  for (const auto& t : model_.resolved_ties()) {
    double v = 0.0;
    for (const auto& [d, w] : t.masters) v += w * u(d);
    for (const auto& [c, f] : t.offsets) v += c * f->value(st.t);
    const int node = model_.dof_node(t.slave), k = t.slave - model_.node_first_dof(node);
    st.x[3 * node + k] = X[3 * node + k] + v;
  }
}

std::vector<double> System::external_force_rate() const {
  std::vector<double> r(model_.num_equations(), 0.0);
  std::vector<std::pair<int, double>> terms;
  for (const auto& l : model_.loads()) {
    equation_terms(l.dof, terms);
    for (const auto& [e, w] : terms) r[e] += w * l.magnitude * (l.scale ? l.scale->derivative(time()) : 0.0);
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
  update_slaves();
}

State System::save() const {
  State s = model_.state();
  const auto contribs = model_.contributions();
  s.history.resize(contribs.size());
  for (std::size_t c = 0; c < contribs.size(); ++c) s.history[c] = contribs[c]->save_history();
  const std::size_t built = std::size_t(model_.built_num_nodes());
  s.X_inserted.assign(model_.reference_positions().begin() + 3 * built, model_.reference_positions().end());
  s.Q_inserted.assign(model_.reference_orientations().begin() + 4 * built, model_.reference_orientations().end());
  return s;
}

void System::restore(const State& s) {
  const auto contribs = model_.contributions();
  const int have = model_.num_nodes(), want = int(s.x.size() / 3), built = model_.built_num_nodes();
  if (want < have)
    throw Error("restore: the state has " + std::to_string(want) + " nodes, the model " + std::to_string(have) +
                " (nodes are inserted, never removed)");
  if (want > have && (s.X_inserted.size() != 3 * std::size_t(want - built) || s.Q_inserted.size() != 4 * std::size_t(want - built)))
    throw Error("restore: the state has " + std::to_string(want) + " nodes but not the reference of the " +
                std::to_string(want - built) + " inserted ones");
  // Histories first: a remeshing body restores its cells (they name the inserted nodes).
  for (std::size_t c = 0; c < contribs.size() && c < s.history.size(); ++c) contribs[c]->load_history(s.history[c]);
  if (want > have) {
    // The state's mesh has more nodes than the model: insert them (at the last body, as
    // System::remesh did), then everything else follows as after a remesh.
    auto& bodies = model_.bodies();
    std::vector<NewNode> nodes(want - have);
    for (int i = have; i < want; ++i) {
      NewNode& p = nodes[i - have];
      for (int k = 0; k < 3; ++k) p.X[k] = s.X_inserted[3 * (i - built) + k], p.x[k] = s.x[3 * i + k];
      for (int k = 0; k < 4; ++k) p.Q[k] = s.Q_inserted[4 * (i - built) + k], p.q[k] = s.q[4 * i + k];
    }
    LayoutChange change;
    change.old_num_nodes = have;
    model_.append_nodes(int(bodies.size()) - 1, nodes);
    change.num_nodes = model_.num_nodes();
    change.body_first_node = bodies.back().first_node;
    change.body_num_nodes = bodies.back().num_nodes;
    change.version = model_.layout_version();
    model_.state() = s;
    const StateView v = model_.view();
    for (auto* c : contribs) c->on_layout_change(change, v);
    g_.assign(model_.num_equations(), 0.0);
    g_all_.assign(model_.num_dofs(), 0.0);
    f_ext_.assign(model_.num_equations(), 0.0);
    assembly_->versions.clear();
  }
  model_.state() = s;
  set_time(s.t);
  in_step_ = false;
  searched_ = false;
}

void System::begin_step(double dt) {
  if (in_step_) throw Error("begin_step: the previous step was neither accepted nor rejected");
  step_dt_ = dt;
  start_ = save();
  search(nullptr, true);
  in_step_ = true;
}

bool System::search_covers_trial() const {
  const StateView v = model_.view();
  for (auto* c : model_.contributions())
    if (!c->search_covers(v)) return false;
  return true;
}

std::optional<std::string> System::inadmissible_trial() const {
  if (!in_step_) throw Error("inadmissible_trial: no open step");
  ScopedTimer timer(timers_, "contact");  // the contact models' step rule, beside their search
  const StateView trial = model_.view();
  StateView committed = trial;
  committed.x = start_.x.data();
  committed.q = start_.q.data();
  committed.v = start_.v.empty() ? nullptr : start_.v.data();
  committed.a = start_.a.empty() ? nullptr : start_.a.data();
  committed.t = start_.t;
  committed.dt = start_.dt;
  const auto contribs = model_.contributions();
  const std::size_t nb = model_.bodies().size();
  for (std::size_t c = 0; c < contribs.size(); ++c)
    if (auto why = contribs[c]->inadmissible(committed, trial))
      return (c < nb ? model_.bodies()[c].name : model_.interactions()[c - nb].name) + ": " + *why;
  return std::nullopt;
}

void System::restart_step_with_sweep() {
  if (!in_step_) throw Error("restart_step_with_sweep: no open step");
  const std::vector<double> trial_x = model_.state().x;
  const State start = start_;
  restore(start);
  start_ = start;
  search(trial_x.data(), true);
  in_step_ = true;
}

void System::accept_step() {
  if (!in_step_) throw Error("accept_step: no open step");
  ScopedTimer timer(timers_, "accept");  // the contributions' commit (a contact model evaluates every pair there)
  const StateView v = model_.view();
  for (auto* c : model_.contributions()) c->accept_step(v);
  in_step_ = false;
  searched_ = false;  // the next step (or evaluation outside one) searches at the new state
  start_ = State{};
}

bool System::remesh() {
  if (in_step_) throw Error("remesh: a step is open");
  auto& bodies = model_.bodies();
  bool changed = false;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    Element& el = *bodies[b].element;
    if (!el.remeshes()) continue;
    const std::vector<NewNode> nodes = el.remesh(model_.view());
    if (nodes.empty()) continue;
    LayoutChange change;
    change.old_num_nodes = model_.num_nodes();
    model_.append_nodes(int(b), nodes);
    change.num_nodes = model_.num_nodes();
    change.body_first_node = bodies[b].first_node;
    change.body_num_nodes = bodies[b].num_nodes;
    change.version = model_.layout_version();
    const StateView v = model_.view();
    for (auto* c : model_.contributions()) c->on_layout_change(change, v);
    changed = true;
  }
  if (!changed) return false;
  g_.assign(model_.num_equations(), 0.0);
  g_all_.assign(model_.num_dofs(), 0.0);
  f_ext_.assign(model_.num_equations(), 0.0);
  set_time(model_.state().t);
  assembly_->versions.clear();  // the pattern is rebuilt at the next search or evaluation
  searched_ = false;
  return true;
}

void System::reject_step() {
  if (!in_step_) throw Error("reject_step: no open step");
  const State start = std::move(start_);
  restore(start);
  start_ = State{};
}

System::Configuration System::configuration() const {
  const State& st = model_.state();
  return {st.t, st.x, st.q};
}

void System::set_configuration(const Configuration& c) {
  auto& st = model_.state();
  st.x = c.x;
  st.q = c.q;
  st.t = c.t;  // q already holds the prescribed rotations at c.t: set_time adds none
  set_time(c.t);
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

void System::apply_inverse(const double* b, double* x) {
  ScopedTimer t(timers_, "solve");
  solver_.apply_inverse(b, x);
}

}  // namespace tendril
