#include "rigid_cavity.hpp"

#include <algorithm>
#include <cmath>

namespace tendril::cavity {

WallLaw hertz_wall(double k, double delta) {
  if (delta <= 0) return {0, 0, 0};
  const double s = std::sqrt(delta);
  return {0.4 * k * delta * delta * s, k * delta * s, 1.5 * k * s};
}

RigidCavity::RigidCavity(const InteractionArgs& a) : bodies_(a.bodies) {
  const auto& c = a.params.reals("center");
  for (int k = 0; k < 3; ++k) center_[k] = c[k];
  R_ = a.params.real("radius");
  scale_ = a.params.time_function("radius_scale");
  if (a.params.has("stiffness")) k_given_ = a.params.real("stiffness");
  if (a.params.has("wall.E")) E_ = a.params.real("wall.E");
  nu_ = a.params.real("wall.nu");
  if (k_given_ == 0 && E_ == 0)
    throw InputError(a.params.origin(), "give either 'stiffness' (N/m^1.5) or the Hertz modulus 'wall.E' (Pa) of the cavity contact");
  build_points();
}

void RigidCavity::on_layout_change(const LayoutChange& change, const StateView&) {
  for (auto& b : bodies_)
    if (b.first_node == change.body_first_node) b.num_nodes = change.body_num_nodes;
  build_points();
  ++version_;
}

void RigidCavity::build_points() {
  groups_ = CouplingList{};
  weights_.clear();
  radius_.clear();
  group_body_.clear();
  group_vertex_.clear();
  // Every vertex of the bodies' contact surfaces (a beam node; a shell node's limit point) is a
  // sphere of the largest radius (or half thickness) of the primitives it belongs to. A body
  // without a contact surface contributes its nodes' points with radius 0.
  int body = 0, vertex = 0;
  auto add_point = [&](const std::vector<NodeWeight>& terms, double radius) {
    group_body_.push_back(body);
    group_vertex_.push_back(vertex++);
    std::vector<int> nodes;
    std::vector<double> w;
    for (const NodeWeight& nw : terms) nodes.push_back(nw.node), w.push_back(nw.weight);
    groups_.add(nodes.data(), int(nodes.size()));
    weights_.push_back(std::move(w));
    radius_.push_back(radius);
  };
  for (const auto& b : bodies_) {
    vertex = 0;
    const ContactSurface s = b.element->contact_surface();
    if (s.num_vertices() == 0) {
      for (int n = 0; n < b.num_nodes; ++n) add_point(b.element->node_point(b.first_node + n), 0.0);
      ++body;
      continue;
    }
    std::vector<double> r(s.num_vertices(), 0.0);
    for (const auto& seg : s.segments) r[seg.v0] = std::max(r[seg.v0], seg.radius), r[seg.v1] = std::max(r[seg.v1], seg.radius);
    for (const auto& t : s.triangles)
      for (int v : {t.v0, t.v1, t.v2}) r[v] = std::max(r[v], 0.5 * t.thickness);
    for (int v = 0; v < s.num_vertices(); ++v)
      add_point(std::vector<NodeWeight>(s.vertex_terms.begin() + s.vertex_offset[v], s.vertex_terms.begin() + s.vertex_offset[v + 1]), r[v]);
    ++body;
  }
}

double RigidCavity::stiffness_for(double r) const {
  if (k_given_ > 0) return k_given_;
  const double Estar = E_ / (1 - nu_ * nu_);
  return 4.0 / 3.0 * Estar * std::sqrt(std::max(r, 1e-300));
}

void RigidCavity::evaluate(const StateView& s, LocalSink& sink) {
  const double R = R_ * scale_->value(s.t);
  std::vector<double> f, K;
  std::vector<int> offset;
  for (int g = 0; g < groups_.size(); ++g) {
    const int* nodes = groups_.group(g);
    const int count = groups_.group_size(g);
    const std::vector<double>& w = weights_[g];
    double x[3];
    const double delta = overlap(s, g, R, x);
    const double d[3] = {x[0] - center_[0], x[1] - center_[1], x[2] - center_[2]};
    const double rho = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (delta <= 0 || rho == 0) continue;
    const WallLaw law = hertz_wall(stiffness_for(radius_[g]), delta);
    const double n[3] = {d[0] / rho, d[1] / rho, d[2] / rho};
    // Local DOFs node by node; only the translations of the point's nodes see the wall.
    offset.assign(count + 1, 0);
    for (int k = 0; k < count; ++k) offset[k + 1] = offset[k] + s.dofs(nodes[k]);
    const int m = offset[count];
    f.assign(m, 0.0);
    K.assign(std::size_t(m) * m, 0.0);
    // At the point: g = E'(delta) n,  K = E'' n n^T + (E' / rho) (I - n n^T); to the nodes
    // with the point's weights, g_k = w_k g and K_kl = w_k w_l K.
    double Kp[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Kp[i][j] = law.second * n[i] * n[j] + law.first / rho * ((i == j) - n[i] * n[j]);
    for (int k = 0; k < count; ++k) {
      for (int i = 0; i < 3; ++i) f[offset[k] + i] = w[k] * law.first * n[i];
      for (int l = 0; l < count; ++l)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) K[std::size_t(offset[k] + i) * m + offset[l] + j] = w[k] * w[l] * Kp[i][j];
    }
    sink.add_energy(0, law.energy);
    sink.add(g, sink.request().force ? f.data() : nullptr, sink.request().tangent ? K.data() : nullptr);
  }
}

double RigidCavity::overlap(const StateView& s, int g, double R, double x[3]) const {
  const int* nodes = groups_.group(g);
  const int count = groups_.group_size(g);
  const std::vector<double>& w = weights_[g];
  x[0] = x[1] = x[2] = 0.0;
  for (int k = 0; k < count; ++k)
    for (int i = 0; i < 3; ++i) x[i] += w[k] * s.pos(nodes[k])[i];
  const double d[3] = {x[0] - center_[0], x[1] - center_[1], x[2] - center_[2]};
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + radius_[g] - R;
}

std::vector<std::pair<std::string, double>> RigidCavity::quantities(const StateView& s) const {
  const double R = R_ * scale_->value(s.t);
  int contacts = 0;
  double x[3];
  for (int g = 0; g < groups_.size(); ++g) contacts += overlap(s, g, R, x) > 0;
  return {{"contacts", double(contacts)}};
}

std::vector<ContactRecord> RigidCavity::contacts(const StateView& s) const {
  const double R = R_ * scale_->value(s.t);
  std::vector<ContactRecord> out;
  for (int g = 0; g < groups_.size(); ++g) {
    double x[3];
    const double delta = overlap(s, g, R, x);
    const double d[3] = {x[0] - center_[0], x[1] - center_[1], x[2] - center_[2]};
    const double rho = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (delta <= 0 || rho == 0) continue;
    ContactRecord c;
    c.body_a = group_body_[g];
    c.primitive_a = group_vertex_[g];
    for (int i = 0; i < 3; ++i) c.point[i] = x[i], c.normal[i] = d[i] / rho;  // towards the wall
    c.gap = -delta;
    c.normal_force = hertz_wall(stiffness_for(radius_[g]), delta).first;
    out.push_back(c);
  }
  return out;
}

}  // namespace tendril::cavity
