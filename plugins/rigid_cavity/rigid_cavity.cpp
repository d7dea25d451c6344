#include "rigid_cavity.hpp"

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
  for (const auto& b : bodies_)
    for (int n = 0; n < b.num_nodes; ++n) groups_.add({b.first_node + n});
  radius_.assign(groups_.size(), 0.0);
}

double RigidCavity::stiffness_for(double r) const {
  if (k_given_ > 0) return k_given_;
  const double Estar = E_ / (1 - nu_ * nu_);
  return 4.0 / 3.0 * Estar * std::sqrt(std::max(r, 1e-300));
}

void RigidCavity::update(const StateView& s) {
  if (radii_known_) return;
  // Contact radius of a node: the largest radius (or half thickness) of the primitives it touches.
  int g = 0;
  for (const auto& b : bodies_) {
    const ContactPrimitives p = b.element->contact_primitives(s);
    std::vector<double> r(b.num_nodes, 0.0);
    auto touch = [&](int node, double rad) {
      const int local = node - b.first_node;
      if (local >= 0 && local < b.num_nodes) r[local] = std::max(r[local], rad);
    };
    for (const auto& seg : p.segments) { touch(seg.a, seg.radius); touch(seg.b, seg.radius); }
    for (const auto& t : p.triangles) { touch(t.a, 0.5 * t.thickness); touch(t.b, 0.5 * t.thickness); touch(t.c, 0.5 * t.thickness); }
    for (int n = 0; n < b.num_nodes; ++n) radius_[g++] = r[n];
  }
  radii_known_ = true;
}

void RigidCavity::evaluate(const StateView& s, LocalSink& sink) {
  const double R = R_ * scale_->value(s.t);
  contacts_ = 0;
  double f[6], K[36];
  for (int g = 0; g < groups_.size(); ++g) {
    const int node = groups_.group(g)[0];
    const double* x = s.pos(node);
    const double d[3] = {x[0] - center_[0], x[1] - center_[1], x[2] - center_[2]};
    const double rho = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double delta = rho + radius_[g] - R;
    if (delta <= 0 || rho == 0) continue;
    ++contacts_;
    const WallLaw w = hertz_wall(stiffness_for(radius_[g]), delta);
    const double n[3] = {d[0] / rho, d[1] / rho, d[2] / rho};
    const int m = s.dofs(node);
    std::fill(f, f + m, 0.0);
    std::fill(K, K + m * m, 0.0);
    // g = E'(delta) n;  K = E'' n n^T + (E' / rho) (I - n n^T)
    for (int i = 0; i < 3; ++i) {
      f[i] = w.first * n[i];
      for (int j = 0; j < 3; ++j) K[i * m + j] = w.second * n[i] * n[j] + w.first / rho * ((i == j) - n[i] * n[j]);
    }
    sink.add_energy(0, w.energy);
    sink.add(g, sink.request().force ? f : nullptr, sink.request().tangent ? K : nullptr);
  }
}

std::vector<std::pair<std::string, double>> RigidCavity::statistics() const { return {{"contacts", double(contacts_)}}; }

}  // namespace tendril::cavity
