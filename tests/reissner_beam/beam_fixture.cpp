#include "beam_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <tendril/params.hpp>

namespace tendril::beam::testing {

Mesh straight_mesh(const Vec3& a, const Vec3& b, int n) {
  Mesh m;
  for (int i = 0; i <= n; ++i) {
    const Vec3 p = a + (b - a) * (double(i) / n);
    m.nodes.push_back({p.x(), p.y(), p.z()});
  }
  for (int i = 0; i < n; ++i) m.cells.insert(m.cells.end(), {i, i + 1});
  return m;
}

Mesh circle_mesh(double R, int n) {
  Mesh m;
  for (int i = 0; i < n; ++i) {
    const double phi = 2 * std::numbers::pi * i / n;
    m.nodes.push_back({R * std::cos(phi), R * std::sin(phi), 0.0});
  }
  for (int i = 0; i < n; ++i) m.cells.insert(m.cells.end(), {i, (i + 1) % n});
  m.closed = true;
  return m;
}

BeamFixture::BeamFixture(const Mesh& mesh, BeamProperties props) {
  static const Params no_params;
  ElementArgs args{no_params, mesh, 0, "beam"};
  auto element = std::make_unique<ReissnerBeamElement>(args, std::move(props));
  beam = element.get();
  model.add_body("beam", "reissner_beam", mesh, std::move(element));
}

void BeamFixture::fix(int node, std::vector<int> local) {
  for (int k : local) model.add_constraint({6 * node + k, nullptr});
}

void BeamFixture::load(int node, int local, double value) {
  model.add_load({6 * node + local, value, make_linear(0.0, 1.0)});
}

void BeamFixture::finalize() {
  model.finalize();
  system = std::make_unique<System>(model, timers);
  // LDL^T: compressed columns past buckling and rings grown in one step have indefinite
  // tangents, and under a dead end moment the symmetric tangent is indefinite out of plane
  // (a spatially fixed moment is not conservative in 3D; in-plane Newton is exact).
  system->solver().set_kind(Factorization::LDLT);
}

int BeamFixture::solve(double t, double tol, int max_iterations) {
  system->set_time(t);
  residual_history.clear();
  std::vector<double> dq(system->num_equations());
  for (int it = 0; it <= max_iterations; ++it) {
    system->evaluate(true);
    const std::vector<double> r = system->residual();
    double norm = 0;
    for (double v : r) norm = std::max(norm, std::fabs(v));
    residual_history.push_back(norm);
    if (!std::isfinite(norm)) break;
    if (norm <= tol) return it;
    const FactorResult f = system->factorize(system->tangent());
    if (!f.ok) throw std::runtime_error("tangent factorization failed: " + f.message);
    system->solve(r, dq);
    system->apply_increment(dq);
  }
  throw std::runtime_error("Newton did not converge at t = " + std::to_string(t) + ", last |r| = " +
                           std::to_string(residual_history.back()));
}

Vec3 BeamFixture::position(int node) const {
  const auto& x = model.state().x;
  return Vec3(x[3 * node], x[3 * node + 1], x[3 * node + 2]);
}

Mat3 BeamFixture::triad(int node) const { return quat_to_matrix(model.state().q.data() + 4 * node); }

}  // namespace tendril::beam::testing
