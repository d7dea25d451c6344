#include "test_contributions.hpp"

#include <vector>

namespace tendril::test {

void add_spring(const StateView& s, int a, int b, double k, const Vec3& d, int stride, LocalSink& sink, int group,
                double& energy) {
  const int m = 2 * stride;
  std::vector<double> f(m, 0.0), K(m * m, 0.0);
  double r[3];
  for (int i = 0; i < 3; ++i) r[i] = s.pos(b)[i] - s.pos(a)[i] - d[i];
  for (int i = 0; i < 3; ++i) {
    f[i] = -k * r[i];
    f[stride + i] = k * r[i];
    K[i * m + i] = K[(stride + i) * m + stride + i] = k;
    K[i * m + stride + i] = K[(stride + i) * m + i] = -k;
  }
  energy = 0.5 * k * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const auto& req = sink.request();
  sink.add(group, req.force ? f.data() : nullptr, req.tangent ? K.data() : nullptr);
  if (req.energy) sink.add_energy(0, energy);
}

SpringElement::SpringElement(const ElementArgs& args, double k, Vec3 d, int dofs_per_node, double circulation)
    : Element(args), k_(k), d_(d), dofs_(dofs_per_node), circulation_(circulation) {
  const Mesh& m = args.mesh;
  for (int c = 0; c < m.num_cells(); ++c)
    groups_.add({args.first_node + m.cells[2 * c], args.first_node + m.cells[2 * c + 1]});
}

void SpringElement::evaluate(const StateView& state, LocalSink& sink) {
  ++evaluations;
  for (int g = 0; g < groups_.size(); ++g) {
    double e;
    add_spring(state, groups_.group(g)[0], groups_.group(g)[1], k_, d_, dofs_, sink, g, e);
    if (circulation_ != 0.0) add_circulation(state, g, sink);
  }
}

void SpringElement::add_circulation(const StateView& s, int g, LocalSink& sink) const {
  const int a = groups_.group(g)[0], b = groups_.group(g)[1], m = 2 * dofs_;
  std::vector<double> f(m, 0.0), K(m * m, 0.0);
  const double r[3] = {s.pos(b)[0] - s.pos(a)[0], s.pos(b)[1] - s.pos(a)[1], s.pos(b)[2] - s.pos(a)[2]};
  const double c = circulation_;
  const double fb[3] = {-c * r[1], c * r[0], 0.0};  // c e_z x r
  const double Z[3][3] = {{0, -c, 0}, {c, 0, 0}, {0, 0, 0}};  // d fb / d x_b = c [e_z]x
  for (int i = 0; i < 3; ++i) {
    f[i] = -fb[i];
    f[dofs_ + i] = fb[i];
    for (int j = 0; j < 3; ++j) {
      K[i * m + j] = Z[i][j];                        // d g_a / d x_a
      K[i * m + dofs_ + j] = -Z[i][j];               // d g_a / d x_b
      K[(dofs_ + i) * m + j] = -Z[i][j];             // d g_b / d x_a
      K[(dofs_ + i) * m + dofs_ + j] = Z[i][j];      // d g_b / d x_b
    }
  }
  const auto& req = sink.request();
  sink.add(g, req.force ? f.data() : nullptr, req.tangent ? K.data() : nullptr);
}

void PairSprings::evaluate(const StateView& state, LocalSink& sink) {
  for (int g = 0; g < pairs_.size(); ++g) {
    double e;
    const int a = pairs_.group(g)[0], b = pairs_.group(g)[1];
    if (state.dofs(a) != state.dofs(b) || !active_[g]) continue;  // the tests pair nodes of one kind
    add_spring(state, a, b, k_, {0, 0, 0}, state.dofs(a), sink, g, e);
  }
}

void register_test_rod(Registry& r) {
  Schema s;
  s.real("material.E", "Pa", "spring stiffness (used as k)").required().positive();
  s.real("material.nu", "-", "Poisson's ratio").defaults(0.3).greater_than(-1.0).less_than(0.5);
  s.string("section.shape", "cross-section shape").one_of({"circle", "square"}).defaults(std::string("circle"));
  s.boolean("rotations", "6 DOFs per node instead of 3").defaults(false);
  s.integer("layers", "number of layers").at_least(1).defaults(std::int64_t(1));
  s.add("offset", ParamType::RealList, "m", "an offset vector").size(3).defaults(std::vector<double>{0, 0, 0});
  s.time_function("history", "-", "some time-dependent factor").defaults(make_constant(1.0)).non_negative();
  s.real("circulation", "N/m", "circulatory force c e_z x (x_b - x_a) per cell (non-symmetric tangent)").defaults(0.0);
  r.add_element("test_rod", "springs along the mesh cells, for kernel tests", s, [](const ElementArgs& a) {
    Vec3 d{0, 0, 0};
    const Mesh& m = a.mesh;
    if (m.num_cells() > 0)
      for (int i = 0; i < 3; ++i) d[i] = m.nodes[m.cells[1]][i] - m.nodes[m.cells[0]][i];
    return std::make_unique<SpringElement>(a, a.params.real("material.E"), d, a.params.boolean("rotations") ? 6 : 3,
                                           a.params.real("circulation"));
  });
}

}  // namespace tendril::test
