#include "inertia.hpp"

#include <cmath>
#include <algorithm>
#include <string>

#include <tendril/error.hpp>

#include "rotation.hpp"

namespace tendril::dynamics {
namespace {

// Receives one body's local mass blocks and sorts every entry into translational (free
// equations, upper triangle: a mass matrix is symmetric, whatever the tangent's storage) or a node's spatial rotational block (all three DOFs, so
// nodes with constrained rotations still get their whole inertia).
class MassCollector final : public LocalSink {
 public:
  struct Triplet { int I, J; double m; };
  MassCollector(const Model& model, const Body& body, std::vector<Triplet>& trans, std::vector<Eigen::Matrix3d>& rot,
                std::vector<char>& has_rot)
      : model_(model), body_(body), trans_(trans), rot_(rot), has_rot_(has_rot) {
    request_.energy = false;
    request_.force = false;
    request_.tangent = true;
  }
  void add(int group, const double*, const double* M) override {
    if (!M) return;
    const CouplingList& cl = body_.element->couplings();
    dofs_.clear();
    const int* nodes = cl.group(group);
    for (int a = 0; a < cl.group_size(group); ++a)
      for (int k = 0; k < model_.node_dofs(nodes[a]); ++k) dofs_.push_back(model_.node_first_dof(nodes[a]) + k);
    const int m = int(dofs_.size());
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const double v = M[i * m + j];
        if (v == 0.0) continue;
        const int di = dofs_[i], dj = dofs_[j];
        const int ni = model_.dof_node(di), nj = model_.dof_node(dj);
        const int li = di - model_.node_first_dof(ni), lj = dj - model_.node_first_dof(nj);
        const bool ri = li >= 3, rj = lj >= 3;
        if (!ri && !rj) {
          const int I = model_.equation(di), J = model_.equation(dj);
          if (I < 0 || J < 0 || I > J || (I == J && i > j)) continue;  // symmetric: upper once
          trans_.push_back({I, J, v});
        } else if (ri && rj && ni == nj) {
          rot_[ni](li - 3, lj - 3) += v;
          has_rot_[ni] = 1;
        } else {
          throw Error("body '" + body_.name + "': its mass matrix couples " +
                      std::string(ri && rj ? "rotations of different nodes" : "rotations with translations") +
                      "; the dynamic integrators need rotary inertia lumped per node");
        }
      }
  }
  void add_energy(int, double) override {}

 private:
  const Model& model_;
  const Body& body_;
  std::vector<Triplet>& trans_;
  std::vector<Eigen::Matrix3d>& rot_;
  std::vector<char>& has_rot_;
  std::vector<int> dofs_;
};

}  // namespace

void Inertia::assemble(System& sys) {
  const Model& model = sys.model();
  std::vector<MassCollector::Triplet> trans;
  std::vector<Eigen::Matrix3d> rot(model.num_nodes(), Eigen::Matrix3d::Zero());
  std::vector<char> has_rot(model.num_nodes(), 0);
  const StateView view = model.view();
  for (const Body& b : model.bodies()) {
    if (!b.element->has_mass()) continue;
    MassCollector sink(model, b, trans, rot, has_rot);
    b.element->mass(view, sink);
  }
  // Collected again after every step (growing bodies gain mass), mostly in the same order as
  // before: then each triplet goes to the entry it went to last time, summed in the same order,
  // and the entries' places in the tangent's pattern stay (no sort, no lookup).
  bool same_layout = trans.size() == slot_.size();
  for (std::size_t k = 0; same_layout && k < trans.size(); ++k)
    same_layout = entries_[slot_[k]].I == trans[k].I && entries_[slot_[k]].J == trans[k].J;
  if (!same_layout) {
    // Merge duplicates (shared nodes): sort by (I, J) and sum.
    struct Keyed { int I, J, k; };
    std::vector<Keyed> sorted(trans.size());
    for (std::size_t k = 0; k < trans.size(); ++k) sorted[k] = {trans[k].I, trans[k].J, int(k)};
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.I != b.I ? a.I < b.I : a.J < b.J; });
    entries_.clear();
    slot_.assign(trans.size(), -1);
    sum_order_.clear();
    for (const Keyed& t : sorted) {
      if (entries_.empty() || entries_.back().I != t.I || entries_.back().J != t.J) entries_.push_back({t.I, t.J, 0.0});
      slot_[t.k] = int(entries_.size()) - 1;
      sum_order_.push_back(t.k);
    }
    pattern_id_ = 0;
  }
  for (Entry& e : entries_) e.m = 0.0;
  for (int k : sum_order_) entries_[slot_[k]].m += trans[k].m;
  rot_.clear();
  for (int node = 0; node < model.num_nodes(); ++node) {
    if (!has_rot[node]) continue;
    RotationalNode r;
    r.node = node;
    r.dof0 = model.node_first_dof(node) + 3;
    for (int k = 0; k < 3; ++k) r.eq[k] = model.equation(r.dof0 + k);
    const Eigen::Matrix3d R = rotation_matrix(model.state().q.data() + 4 * node);
    const Eigen::Matrix3d S = 0.5 * (rot[node] + rot[node].transpose());
    r.J = R.transpose() * S * R;
    rot_.push_back(r);
  }
}

void Inertia::multiply(const std::vector<double>& x, std::vector<double>& y) const {
  y.assign(x.size(), 0.0);
  for (const Entry& e : entries_) {
    y[e.I] += e.m * x[e.J];
    if (e.I != e.J) y[e.J] += e.m * x[e.I];
  }
}

void Inertia::add_translational(SparseMatrix& A, double c) {
  if (pattern_id_ != A.pattern_id || pos_.size() != entries_.size()) {
    pos_.resize(entries_.size());
    mirror_pos_.assign(entries_.size(), -1);
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      const int I = entries_[k].I, J = entries_[k].J;
      pos_[k] = A.find(I, J);
      if (A.full() && I != J) mirror_pos_[k] = A.find(J, I);  // both triangles are stored
      if (pos_[k] < 0 || (A.full() && I != J && mirror_pos_[k] < 0))
        throw Error("mass entry (" + std::to_string(I) + ", " + std::to_string(J) + ") outside the tangent's pattern");
    }
    pattern_id_ = A.pattern_id;
  }
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    A.value[pos_[k]] += c * entries_[k].m;
    if (mirror_pos_[k] >= 0) A.value[mirror_pos_[k]] += c * entries_[k].m;
  }
}

void Inertia::add_rotational(SparseMatrix& A, const Model& model, double c) const {
  for (const RotationalNode& r : rot_) {
    const Eigen::Matrix3d R = rotation_matrix(model.state().q.data() + 4 * r.node);
    add_rotational_block(A, r, c * (R * r.J * R.transpose()));
  }
}

void Inertia::add_rotational_block(SparseMatrix& A, const RotationalNode& r, const Eigen::Matrix3d& B) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int I = r.eq[i], J = r.eq[j];
      if (I < 0 || J < 0 || (!A.full() && I > J)) continue;
      const int p = A.find(I, J);
      if (p < 0) throw Error("rotational inertia of node " + std::to_string(r.node) + " outside the tangent's pattern");
      A.value[p] += B(i, j);
    }
}

std::vector<double> Inertia::lumped_translational(int n) const {
  std::vector<double> d(n, 0.0);
  for (const Entry& e : entries_) {
    d[e.I] += e.m;
    if (e.I != e.J) d[e.J] += e.m;
  }
  return d;
}

}  // namespace tendril::dynamics
