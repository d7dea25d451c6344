#include "tendril/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tendril/error.hpp"
#include "tendril/so3.hpp"

namespace tendril {

Model::Model() = default;
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

int Model::add_body(const std::string& name, const std::string& type, const Mesh& mesh, std::unique_ptr<Element> element) {
  if (!element) throw Error("body '" + name + "': the element factory returned nothing");
  if (find_body(name) >= 0) throw Error("two bodies are named '" + name + "'");
  const int dpn = element->dofs_per_node();
  if (dpn != 3 && dpn != 6) throw Error("body '" + name + "': dofs_per_node must be 3 or 6, the element says " + std::to_string(dpn));
  Body b;
  b.name = name;
  b.element_type = type;
  b.first_node = num_nodes();
  b.num_nodes = mesh.num_nodes();
  b.element = std::move(element);
  if (!mesh.ghost.empty() && mesh.ghost.size() != mesh.nodes.size())
    throw Error("body '" + name + "': the mesh has " + std::to_string(mesh.ghost.size()) + " ghost flags for " +
                std::to_string(mesh.nodes.size()) + " nodes");
  const std::size_t first = X_.size() / 3;
  if (!mesh.ghost.empty() || !ghost_.empty()) ghost_.resize(first, 0);
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const auto& p = mesh.nodes[i];
    X_.insert(X_.end(), p.begin(), p.end());
    Q_.insert(Q_.end(), {1.0, 0.0, 0.0, 0.0});
    node_dofs_.push_back(dpn);
    if (!ghost_.empty() || !mesh.ghost.empty()) ghost_.push_back(mesh.ghost.empty() ? 0 : mesh.ghost[i]);
  }
  bodies_.push_back(std::move(b));
  return int(bodies_.size()) - 1;
}

int Model::add_interaction(Interaction i) {
  if (!i.model) throw Error("interaction '" + i.name + "': the factory returned nothing");
  interactions_.push_back(std::move(i));
  return int(interactions_.size()) - 1;
}

void Model::add_constraint(Constraint c) {
  // A later constraint on the same DOF replaces an earlier one (fix, then prescribe); the
  // index keeps this O(1), so `{all: true, fix: all}` on a large body stays linear.
  const auto [it, fresh] = constraint_index_.try_emplace(c.dof, constraints_.size());
  if (!fresh) {
    constraints_[it->second] = std::move(c);
    return;
  }
  constraints_.push_back(std::move(c));
}

void Model::add_load(PointLoad l) { loads_.push_back(std::move(l)); }

void Model::add_tie(Tie t) { ties_.push_back(std::move(t)); }

std::string Model::dof_name(int dof) const {
  static const char* names[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  if (dof < 0 || dof >= num_dofs_) return "DOF " + std::to_string(dof);
  const int node = dof_node_[dof];
  std::string s = "node " + std::to_string(node);
  for (const auto& b : bodies_)
    if (node >= b.first_node && node < b.first_node + b.num_nodes)
      s = "body '" + b.name + "' node " + std::to_string(node - b.first_node);
  return s + " " + names[dof - node_first_dof_[node]];
}

void Model::number_dofs() {
  const int n = num_nodes();
  node_first_dof_.assign(n, 0);
  dof_node_.clear();
  num_dofs_ = 0;
  for (int i = 0; i < n; ++i) {
    node_first_dof_[i] = num_dofs_;
    for (int k = 0; k < node_dofs_[i]; ++k) dof_node_.push_back(i);
    num_dofs_ += node_dofs_[i];
  }
}

void Model::number_equations() {
  equation_dof_.clear();
  for (int d = 0; d < num_dofs_; ++d)
    if (equation_[d] == 0) {
      equation_[d] = int(equation_dof_.size());
      equation_dof_.push_back(d);
    }
  num_equations_ = int(equation_dof_.size());
}

bool Model::may_remesh() const {
  for (const auto& b : bodies_)
    if (b.element->remeshes()) return true;
  return false;
}

void Model::finalize() {
  const int n = num_nodes();
  built_num_nodes_ = n;
  number_dofs();
  if (may_remesh()) {
    // New nodes are appended, so old node and DOF numbers (constraints, loads, probes) stay.
    for (std::size_t b = 0; b + 1 < bodies_.size(); ++b)
      if (bodies_[b].element->remeshes())
        throw Error("body '" + bodies_[b].name + "' inserts nodes as it grows and must be the last body of the scene");
    if (!ties_.empty()) throw Error("body '" + bodies_.back().name + "' inserts nodes as it grows: the scene must not have ties");
    for (const auto& i : interactions_)
      if (!i.model->follows_layout_changes())
        throw Error("interaction '" + i.name + "' (" + i.type + ") cannot follow the nodes body '" + bodies_.back().name +
                    "' inserts as it grows");
  }
  for (const auto& b : bodies_) b.element->reference_orientations(Q_.data() + 4 * b.first_node);
  for (int i = 0; i < n; ++i) {
    double* q = Q_.data() + 4 * i;
    const double nq = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(nq > 0) || !std::isfinite(nq)) throw Error("node " + std::to_string(i) + ": invalid reference orientation");
    for (int k = 0; k < 4; ++k) q[k] /= nq;
  }
  equation_.assign(num_dofs_, 0);
  for (const auto& c : constraints_) {
    if (c.dof < 0 || c.dof >= num_dofs_) throw Error("constraint on DOF " + std::to_string(c.dof) + " outside the model");
    equation_[c.dof] = -1;
  }
  resolve_ties();  // marks slave DOFs with -1 too
  for (const auto& l : loads_)
    if (l.dof < 0 || l.dof >= num_dofs_) throw Error("load on DOF " + std::to_string(l.dof) + " outside the model");
  number_equations();
  state_.t = 0.0;
  state_.x = X_;
  state_.q = Q_;
  state_.v.assign(num_dofs_, 0.0);
  state_.a.assign(num_dofs_, 0.0);
  state_.history.assign(bodies_.size() + interactions_.size(), {});
  // Prescribed rotations start at their value at t = 0 (positions do so in System::set_time;
  // rotations are applied there as increments, so their initial value is applied here).
  std::vector<so3::Vec3> theta(n, so3::Vec3{0, 0, 0});
  std::vector<char> rotated(n, 0);
  for (const auto& c : constraints_) {
    const int node = dof_node_[c.dof];
    const int local = c.dof - node_first_dof_[node];
    if (local >= 3 && c.value) {
      theta[node][local - 3] += c.value->value(0.0);
      rotated[node] = 1;
    }
  }
  for (int i = 0; i < n; ++i)
    if (rotated[i]) {
      double* q = state_.q.data() + 4 * i;
      const auto qn = so3::spatial_update({q[0], q[1], q[2], q[3]}, theta[i]);
      std::copy(qn.begin(), qn.end(), q);
    }
}

void Model::append_nodes(int body, const std::vector<NewNode>& nodes) {
  if (body != int(bodies_.size()) - 1) throw Error("append_nodes: only the last body may insert nodes");
  Body& b = bodies_[body];
  const int dpn = b.element->dofs_per_node();
  for (const NewNode& p : nodes) {
    X_.insert(X_.end(), p.X, p.X + 3);
    Q_.insert(Q_.end(), p.Q, p.Q + 4);
    state_.x.insert(state_.x.end(), p.x, p.x + 3);
    state_.q.insert(state_.q.end(), p.q, p.q + 4);
    state_.v.insert(state_.v.end(), p.v, p.v + dpn);
    state_.a.insert(state_.a.end(), p.a, p.a + dpn);
    node_dofs_.push_back(dpn);
    if (!ghost_.empty()) ghost_.push_back(0);
  }
  b.num_nodes += int(nodes.size());
  number_dofs();
  equation_.resize(num_dofs_, 0);  // constrained DOFs keep their -1; the new ones are free
  for (int& e : equation_) e = e < 0 ? -1 : 0;
  number_equations();
  ++layout_version_;
}

int Model::find_body(const std::string& name) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].name == name) return int(i);
  return -1;
}

std::vector<Contribution*> Model::contributions() const {
  std::vector<Contribution*> c;
  for (const auto& b : bodies_) c.push_back(b.element.get());
  for (const auto& i : interactions_) c.push_back(i.model.get());
  return c;
}

StateView Model::view() const {
  StateView v;
  v.num_nodes = num_nodes();
  v.x = state_.x.data();
  v.X = X_.data();
  v.q = state_.q.data();
  v.Q = Q_.data();
  v.node_dofs = node_dofs_.data();
  v.node_first_dof = node_first_dof_.data();
  v.v = state_.v.empty() ? nullptr : state_.v.data();
  v.a = state_.a.empty() ? nullptr : state_.a.data();
  v.t = state_.t;
  v.dt = state_.dt;
  v.velocity_per_displacement = state_.velocity_per_displacement;
  return v;
}

int Model::nearest_node(const double p[3], int body) const {
  int lo = 0, hi = num_nodes();
  if (body >= 0) {
    lo = bodies_.at(body).first_node;
    hi = lo + bodies_.at(body).num_nodes;
  }
  const auto& x = state_.x.empty() ? X_ : state_.x;
  // long double: squares of finite doubles (up to 1e616) do not overflow, so a far point still
  // has a nearest node; NaN coordinates (never from a scene) fall back to the first node.
  int best = lo < hi ? lo : -1;
  long double bd = std::numeric_limits<long double>::infinity();
  for (int i = lo; i < hi; ++i) {
    const long double dx = (long double)x[3 * i] - p[0], dy = (long double)x[3 * i + 1] - p[1],
                      dz = (long double)x[3 * i + 2] - p[2];
    const long double d = dx * dx + dy * dy + dz * dz;
    if (d < bd) { bd = d; best = i; }
  }
  return best;
}

int near_node(const Model& model, const double p[3], int body, const SourceLocation& where) {
  int lo = 0, hi = model.num_nodes();
  std::string what = "the model";
  if (body >= 0) {
    const Body& b = model.bodies().at(body);
    lo = b.first_node;
    hi = lo + b.num_nodes;
    what = "body '" + b.name + "'";
  }
  const int n = model.nearest_node(p, body);
  if (n < 0) throw InputError(where, what + " has no nodes to select from");
  const auto& X = model.reference_positions();
  long double size2 = 0, dist2 = 0;
  for (int k = 0; k < 3; ++k) {
    double a = X[3 * lo + k], z = a;
    for (int i = lo; i < hi; ++i) a = std::min(a, X[3 * i + k]), z = std::max(z, X[3 * i + k]);
    size2 += (long double)(z - a) * (z - a);
    const long double d = (long double)X[3 * n + k] - p[k];
    dist2 += d * d;
  }
  if (size2 > 0 && dist2 > size2) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the point (%.6g, %.6g, %.6g) is near no node of ", p[0], p[1], p[2]);
    std::string msg = buf + what;
    std::snprintf(buf, sizeof buf, ": the nearest one, node %d, is %.6g away, farther than the size of %s (%.6g)",
                  n - lo, double(std::sqrt(dist2)), body >= 0 ? "the body" : "the model", double(std::sqrt(size2)));
    throw InputError(where, msg + buf);
  }
  return n;
}

}  // namespace tendril
