#include "polar_field.hpp"

#include <array>
#include <cmath>
#include <map>

namespace tendril::polar {

PolarField::PolarField(const InteractionArgs& a) : bodies_(a.bodies) {
  k_ = a.params.real("k");
  p_ = a.params.real("p");
  scale_ = a.params.time_function("scale");
  centroid_ = !a.params.has("center");
  if (!centroid_) {
    const auto& c = a.params.reals("center");
    for (int i = 0; i < 3; ++i) center_[i] = c[i];
  }
  build_points();
  if (points_.empty()) throw InputError(a.params.origin(), "polar_field covers no node: name bodies that have nodes");
}

void PolarField::on_layout_change(const LayoutChange& change, const StateView&) {
  // A body inserted nodes (growth by injection): the new nodes feel the field too.
  for (auto& b : bodies_)
    if (b.first_node == change.body_first_node) b.num_nodes = change.body_num_nodes;
  build_points();
  ++version_;
}

void PolarField::build_points() {
  groups_ = CouplingList{};
  points_.clear();
  group_points_.clear();
  // Body points of every covered node, by global node index.
  std::vector<std::vector<NodeWeight>> raw;
  for (const auto& b : bodies_)
    for (int n = 0; n < b.num_nodes; ++n) raw.push_back(b.element->node_point(b.first_node + n));
  if (raw.empty()) return;
  auto add_group = [&](const std::vector<int>& which) {
    std::map<int, int> local;  // global node -> index in the group
    std::vector<int> nodes;
    for (int r : which)
      for (const NodeWeight& nw : raw[r])
        if (local.emplace(nw.node, int(nodes.size())).second) nodes.push_back(nw.node);
    group_points_.emplace_back();
    for (int r : which) {
      Point pt;
      for (const NodeWeight& nw : raw[r]) {
        pt.local.push_back(local.at(nw.node));
        pt.weight.push_back(nw.weight);
      }
      group_points_.back().push_back(int(points_.size()));
      points_.push_back(std::move(pt));
    }
    groups_.add(nodes.data(), int(nodes.size()));
  };
  if (centroid_) {
    std::vector<int> all(raw.size());
    for (std::size_t r = 0; r < raw.size(); ++r) all[r] = int(r);
    add_group(all);
  } else {
    for (std::size_t r = 0; r < raw.size(); ++r) add_group({int(r)});
  }
}

void PolarField::evaluate(const StateView& s, LocalSink& sink) {
  const double k = k_ * scale_->value(s.t);
  for (int g = 0; g < groups_.size(); ++g) evaluate_group(s, g, group_points_[g], centroid_, k, sink);
}

void PolarField::evaluate_group(const StateView& s, int g, const std::vector<int>& points, bool centroid,
                                double strength, LocalSink& sink) const {
  const int* nodes = groups_.group(g);
  const int count = groups_.group_size(g);
  const int P = int(points.size());
  std::vector<int> offset(count + 1, 0);
  for (int k = 0; k < count; ++k) offset[k + 1] = offset[k] + s.dofs(nodes[k]);
  const int m = offset[count];

  // Body points and the centre.
  std::vector<std::array<double, 3>> x(P, {0, 0, 0});
  double c[3] = {center_[0], center_[1], center_[2]};
  if (centroid) c[0] = c[1] = c[2] = 0;
  for (int a = 0; a < P; ++a) {
    const Point& pt = points_[points[a]];
    for (std::size_t k = 0; k < pt.local.size(); ++k)
      for (int i = 0; i < 3; ++i) x[a][i] += pt.weight[k] * s.pos(nodes[pt.local[k]])[i];
    if (centroid)
      for (int i = 0; i < 3; ++i) c[i] += x[a][i] / P;
  }

  // Per point: Phi, f = dPhi/dy and h = d2Phi/dy2 at y = x - c.
  double energy = 0;
  std::vector<std::array<double, 3>> f(P);
  std::vector<std::array<double, 9>> h(P);
  for (int a = 0; a < P; ++a) {
    const double y[3] = {x[a][0] - c[0], x[a][1] - c[1], x[a][2] - c[2]};
    const double rho = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    energy += strength * std::pow(rho, p_);
    f[a] = {0, 0, 0};
    h[a].fill(0.0);
    // At the centre itself the force is zero (for p = 1 the cone's subgradient) and the
    // curvature of k rho^p is 2k I for p = 2, 0 for p > 2 and unbounded below: left out.
    if (!(rho > 0)) {
      if (p_ == 2)
        for (int i = 0; i < 3; ++i) h[a][4 * i] = 2 * strength;
      continue;
    }
    const double n[3] = {y[0] / rho, y[1] / rho, y[2] / rho};
    const double d1 = strength * p_ * std::pow(rho, p_ - 1);       // dPhi/drho
    const double d2 = strength * p_ * (p_ - 1) * std::pow(rho, p_ - 2);  // d2Phi/drho2
    for (int i = 0; i < 3; ++i) {
      f[a][i] = d1 * n[i];
      for (int j = 0; j < 3; ++j) h[a][3 * i + j] = d2 * n[i] * n[j] + d1 / rho * ((i == j) - n[i] * n[j]);
    }
  }
  sink.add_energy(0, energy);
  const EvalRequest& want = sink.request();
  if (!want.force && !want.tangent) return;

  // Weight of each group node summed over the points (s_n), and u_n = sum_a W_an h_a,
  // for the centroid's dense part; fbar = mean f, H = sum h.
  std::vector<double> sw(count, 0.0);
  std::vector<std::array<double, 9>> u(count);
  for (auto& v : u) v.fill(0.0);
  double fbar[3] = {0, 0, 0};
  std::array<double, 9> H{};
  for (int a = 0; a < P; ++a) {
    const Point& pt = points_[points[a]];
    for (std::size_t k = 0; k < pt.local.size(); ++k) {
      sw[pt.local[k]] += pt.weight[k];
      for (int e = 0; e < 9; ++e) u[pt.local[k]][e] += pt.weight[k] * h[a][e];
    }
    for (int i = 0; i < 3; ++i) fbar[i] += f[a][i] / P;
    for (int e = 0; e < 9; ++e) H[e] += h[a][e];
  }

  std::vector<double> gl(m, 0.0), K;
  for (int a = 0; a < P; ++a) {
    const Point& pt = points_[points[a]];
    for (std::size_t k = 0; k < pt.local.size(); ++k)
      for (int i = 0; i < 3; ++i) gl[offset[pt.local[k]] + i] += pt.weight[k] * f[a][i];
  }
  if (centroid)
    for (int n = 0; n < count; ++n)
      for (int i = 0; i < 3; ++i) gl[offset[n] + i] -= sw[n] * fbar[i];

  if (want.tangent) {
    K.assign(std::size_t(m) * m, 0.0);
    auto at = [&](int n, int i, int q, int j) -> double& { return K[std::size_t(offset[n] + i) * m + offset[q] + j]; };
    // Point by point: sum_a W_an W_aq h_a.
    for (int a = 0; a < P; ++a) {
      const Point& pt = points_[points[a]];
      for (std::size_t k = 0; k < pt.local.size(); ++k)
        for (std::size_t l = 0; l < pt.local.size(); ++l)
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              at(pt.local[k], i, pt.local[l], j) += pt.weight[k] * pt.weight[l] * h[a][3 * i + j];
    }
    // The centre's motion: -(u_n s_q + s_n u_q)/P + H s_n s_q / P^2 (h and H are symmetric).
    if (centroid)
      for (int n = 0; n < count; ++n)
        for (int q = 0; q < count; ++q)
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              at(n, i, q, j) += -(u[n][3 * i + j] * sw[q] + sw[n] * u[q][3 * i + j]) / P +
                                H[3 * i + j] * sw[n] * sw[q] / (double(P) * P);
  }
  sink.add(g, want.force ? gl.data() : nullptr, want.tangent ? K.data() : nullptr);
}

}  // namespace tendril::polar
