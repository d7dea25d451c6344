#include "reissner_beam_element.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <tendril/error.hpp>

#include "reference_triads.hpp"

namespace tendril::beam {
namespace {

Vec3 position(const double* x, int node) { return Vec3(x[3 * node], x[3 * node + 1], x[3 * node + 2]); }

}  // namespace

ReissnerBeamElement::ReissnerBeamElement(const ElementArgs& args, BeamProperties props)
    : Element(args), props_(std::move(props)), body_name_(args.body_name) {
  const Mesh& m = mesh();
  if (m.nodes_per_cell != 2)
    throw Error("reissner_beam body '" + args.body_name + "': cells must have 2 nodes, the mesh has " +
                std::to_string(m.nodes_per_cell));
  std::vector<Vec3> X;
  for (const auto& p : m.nodes) X.emplace_back(p[0], p[1], p[2]);
  if (!m.orientations.empty()) {
    for (const auto& q : m.orientations) triads_.push_back(quat_to_matrix(q.data()));
  } else {
    try {
      triads_ = reference_triads(X, m.cells, m.closed, props_.normal);
    } catch (const std::exception& e) {
      throw Error("reissner_beam body '" + args.body_name + "': " + e.what());
    }
  }
  double s = 0;
  for (int c = 0; c < m.num_cells(); ++c) {
    const int a = m.cells[2 * c], b = m.cells[2 * c + 1];
    const double L = (X[b] - X[a]).norm();
    if (!(L > 0))
      throw Error("reissner_beam body '" + args.body_name + "': element " + std::to_string(c) + " has zero length");
    Mat3 E0;
    try {
      E0 = reference_element_frame(X[a], X[b], triads_[a], triads_[b]);
    } catch (const std::exception&) {
      throw Error("reissner_beam body '" + args.body_name + "': element " + std::to_string(c) +
                  ": the nodal triads' second directors are parallel to the element");
    }
    if (props_.reference == Reference::Straight) {
      // Stress-free when both triads coincide with the element frame: a straight, untwisted
      // rod. The meshed shape then stores its bending from the first step on.
      offset1_.push_back(Mat3::Identity());
      offset2_.push_back(Mat3::Identity());
    } else {
      offset1_.push_back(triads_[a].transpose() * E0);
      offset2_.push_back(triads_[b].transpose() * E0);
    }
    mesh_length_.push_back(L);
    bool grows = true;
    if (props_.growth_nodes)
      grows = a >= props_.growth_nodes->first && a <= props_.growth_nodes->second &&
              b >= props_.growth_nodes->first && b <= props_.growth_nodes->second;
    if (props_.growth_arclength) {
      const double mid = s + 0.5 * L;
      grows = grows && mid >= props_.growth_arclength->first && mid <= props_.growth_arclength->second;
    }
    grows_.push_back(grows);
    s += L;
  }
  cells_ = m.cells;
  num_nodes_ = mesh_nodes_ = m.num_nodes();
  mesh_cells_ = m.num_cells();
  if (props_.injection) {
    // The injection elements: the one that starts at the site, and with both sides the one
    // that ends there; every other keeps its length.
    const int site = props_.injection->site;
    for (int c = 0; c < m.num_cells(); ++c)
      if (m.cells[2 * c] == site && injection_cells_.empty()) injection_cells_.push_back(c), site_end_.push_back(0);
    for (int c = 0; c < m.num_cells() && props_.injection->both_sides; ++c)
      if (m.cells[2 * c + 1] == site) {
        injection_cells_.push_back(c), site_end_.push_back(1);
        break;
      }
    if (injection_cells_.empty())
      throw Error("reissner_beam body '" + args.body_name + "': no element starts at the injection site, node " +
                  std::to_string(site));
    // (Two injection elements share one length: their mean mesh length at l = 1.)
    total_length0_ = s;
    fixed_length_ = s;
    for (int c : injection_cells_) fixed_length_ -= mesh_length_[c];
    if (props_.injection->element_size <= 0) props_.injection->element_size = s / m.num_cells();
    const double h = props_.injection->element_size, L_site = reference_length(injection_cells_[0], 0.0);
    if (L_site > 2 * h)
      throw Error("reissner_beam body '" + args.body_name + "': injection.element_size " + std::to_string(h) +
                  " is less than half the mesh's element at the site (" + std::to_string(L_site) +
                  "): give at least half of it, or a finer mesh");
  }
  build_couplings();
}

void ReissnerBeamElement::build_couplings() {
  couplings_ = CouplingList{};
  colours_.clear();
  for (int c = 0; c < num_cells(); ++c) couplings_.add({first_node() + cells_[2 * c], first_node() + cells_[2 * c + 1]});
  // Greedy colouring: a chain or ring needs 2 or 3 colours.
  std::vector<std::uint64_t> used(num_nodes_, 0);  // bit k: a cell of colour k touches the node
  for (int c = 0; c < num_cells(); ++c) {
    const int a = cells_[2 * c], b = cells_[2 * c + 1];
    int k = 0;
    while (k < 63 && (((used[a] | used[b]) >> k) & 1u)) ++k;
    if (k >= int(colours_.size())) colours_.resize(k + 1);
    colours_[k].push_back(c);
    used[a] |= std::uint64_t(1) << k;
    used[b] |= std::uint64_t(1) << k;
  }
}

bool ReissnerBeamElement::is_injection_cell(int cell) const {
  for (int c : injection_cells_)
    if (c == cell) return true;
  return false;
}

void ReissnerBeamElement::reference_orientations(double* Q) const {
  for (std::size_t i = 0; i < triads_.size(); ++i) {
    const Eigen::Quaterniond q(triads_[i]);
    Q[4 * i] = q.w();
    Q[4 * i + 1] = q.x();
    Q[4 * i + 2] = q.y();
    Q[4 * i + 3] = q.z();
  }
}

double ReissnerBeamElement::reference_length(int cell, double t) const {
  if (props_.injection && is_injection_cell(cell)) {
    // The whole growth of the length enters here: l(t) times the mesh's length, less the rest,
    // shared by the injection elements.
    const double l = props_.growth ? props_.growth->value(t) : 1.0;
    return (l * total_length0_ - fixed_length_) / double(injection_cells_.size());
  }
  if (props_.injection) return mesh_length_[cell];
  if (!props_.growth || !grows_[cell]) return mesh_length_[cell];
  return props_.growth->value(t) * mesh_length_[cell];
}

void ReissnerBeamElement::evaluate_cell(const StateView& state, int c, bool gradient, bool tangent,
                                        CorotationalResult& r) const {
  const int* nodes = couplings_.group(c);
  const double L = reference_length(c, state.t);
  const LocalBeam local(props_.stiffness, L);
  // A natural curvature kappa0 turns the stress-free triads by kappa0 L about e3 along the
  // element, symmetrically about its frame.
  const double half_turn = props_.natural_curvature ? 0.5 * props_.natural_curvature->value(state.t) * L : 0.0;
  evaluate_corotational(position(state.x, nodes[0]), position(state.x, nodes[1]),
                        quat_to_matrix(state.rot(nodes[0])), quat_to_matrix(state.rot(nodes[1])),
                        offset1_[c], offset2_[c], local, L, gradient, tangent, r, Vec3(0, 0, -half_turn),
                        Vec3(0, 0, half_turn));
}

void ReissnerBeamElement::evaluate(const StateView& state, LocalSink& sink) {
  const EvalRequest& want = sink.request();
  if (props_.injection) {
    // Between steps the integrator splits the injection element at 2h (System::remesh); one
    // that reached 4h was not split, and a non-positive one means the length shrank.
    const double L = reference_length(injection_cells_[0], state.t), h = props_.injection->element_size;
    if (!(L > 0) || L > 4 * h)
      throw Error("reissner_beam body '" + body_name_ + "': the injection element's reference length is " +
                  std::to_string(L) + " for an element size of " + std::to_string(h) +
                  (L > 0 ? ": the integrator did not insert elements between steps (static and newmark do), "
                           "or its step grew the length by more than 2 elements"
                         : ": growth by injection cannot remove elements (the length must not shrink)"));
  }
  double e0 = 0, e1 = 0, e2 = 0, e3 = 0;
  auto one = [&](int c, CorotationalResult& r) {
    evaluate_cell(state, c, want.force, want.tangent, r);
    // The tangent is symmetric, so Eigen's column-major array is also the row-major one.
    if (want.force || want.tangent)
      sink.add(c, want.force ? r.gradient.data() : nullptr, want.tangent ? r.tangent.data() : nullptr);
  };
  if (couplings_.size() < props_.parallel_threshold) {
    CorotationalResult r;
    for (int c = 0; c < couplings_.size(); ++c) {
      try {
        one(c, r);
      } catch (const std::runtime_error& e) {
        throw Error("reissner_beam body '" + body_name_ + "', element " + std::to_string(c) + ": " + e.what());
      }
      e0 += r.energy[0]; e1 += r.energy[1]; e2 += r.energy[2]; e3 += r.energy[3];
    }
  } else {
    // The sink accepts concurrent blocks of groups that share no node: one colour at a time.
    // Exceptions must not leave a parallel region: the first failure is kept and rethrown.
    std::string failure;
    for (const auto& cells : colours_) {
      const int n = int(cells.size());
#pragma omp parallel for schedule(static) reduction(+ : e0, e1, e2, e3)
      for (int i = 0; i < n; ++i) {
        CorotationalResult r;
        try {
          one(cells[i], r);
        } catch (const std::exception& e) {
#pragma omp critical(reissner_beam_failure)
          if (failure.empty()) failure = "element " + std::to_string(cells[i]) + ": " + e.what();
        }
        e0 += r.energy[0]; e1 += r.energy[1]; e2 += r.energy[2]; e3 += r.energy[3];
      }
      if (!failure.empty()) throw Error("reissner_beam body '" + body_name_ + "', " + failure);
    }
  }
  if (want.energy) {
    const double energy[4] = {e0, e1, e2, e3};
    for (int k = 0; k < 4; ++k) sink.add_energy(k, energy[k]);
  }
}

void ReissnerBeamElement::mass(const StateView& state, LocalSink& sink) {
  // Translational: lumped (rho A L / 2 per node) or consistent (rho A L / 6 [2 1; 1 2]).
  // Rotational: lumped, the spatial inertia R diag(rho J, rho I1, rho I2) R^T L / 2 of the
  // node's current triad (angular velocities are spatial).
  const Eigen::Vector3d J(props_.rotary_inertia[0], props_.rotary_inertia[1], props_.rotary_inertia[2]);
  for (int c = 0; c < couplings_.size(); ++c) {
    const int* nodes = couplings_.group(c);
    const double L = reference_length(c, state.t), m = props_.mass_per_length * L;
    Mat12 M = Mat12::Zero();
    for (int i = 0; i < 2; ++i) {
      const Mat3 R = quat_to_matrix(state.rot(nodes[i]));
      M.block<3, 3>(6 * i + 3, 6 * i + 3) = 0.5 * L * R * J.asDiagonal() * R.transpose();
    }
    if (props_.consistent_mass) {
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) M.block<3, 3>(6 * i, 6 * j) = (i == j ? m / 3 : m / 6) * Mat3::Identity();
    } else {
      M.block<3, 3>(0, 0) = M.block<3, 3>(6, 6) = 0.5 * m * Mat3::Identity();
    }
    sink.add(c, nullptr, M.data());
  }
}

OutputGeometry ReissnerBeamElement::output(const StateView& state) const {
  OutputGeometry out;
  out.vtk_cell_type = 3;
  out.nodes_per_cell = 2;
  out.cells = cells_;
  OutputField d[3] = {{"d1", 3, {}}, {"d2", 3, {}}, {"d3", 3, {}}};
  for (int i = 0; i < num_nodes_; ++i) {
    const Mat3 R = quat_to_matrix(state.rot(first_node() + i));
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) d[k].values.push_back(R(j, k));
  }
  out.point_fields = {d[0], d[1], d[2]};
  // Per element: curvature |(k2, k3)| and twist k1 of the Darboux vector log(R1^T R2) / L
  // (material components); twist_squared = (twist - reference twist)^2, the paper's
  // theta_3^2 (its integral is 2 U_torsion / GJ); axial strain u / L; energy densities.
  OutputField curvature{"curvature", 1, {}}, twist{"twist", 1, {}}, twist2{"twist_squared", 1, {}},
      strain{"axial_strain", 1, {}};
  OutputField dens[4] = {{"bending_energy_density", 1, {}}, {"torsion_energy_density", 1, {}},
                         {"axial_energy_density", 1, {}}, {"shear_energy_density", 1, {}}};
  CorotationalResult r;
  for (int c = 0; c < couplings_.size(); ++c) {
    const int* nodes = couplings_.group(c);
    const double L = reference_length(c, state.t);
    evaluate_cell(state, c, false, false, r);
    const Vec3 k = rotation_log(quat_to_matrix(state.rot(nodes[0])).transpose() * quat_to_matrix(state.rot(nodes[1]))) / L;
    curvature.values.push_back(std::hypot(k.y(), k.z()));
    twist.values.push_back(k.x());
    const double dtwist = (r.theta2.x() - r.theta1.x()) / L;
    twist2.values.push_back(dtwist * dtwist);
    strain.values.push_back(r.elongation / L);
    for (int p = 0; p < 4; ++p) dens[p].values.push_back(r.energy[p] / L);
  }
  out.cell_fields = {curvature, twist, twist2, strain, dens[0], dens[1], dens[2], dens[3]};
  return out;
}

ContactSurface ReissnerBeamElement::contact_surface() const {
  // Vertices are the nodes (vertex i = the body's node i); one segment of radius r per element.
  ContactSurface s;
  if (props_.contact_radius <= 0) return s;
  for (int n = 0; n < num_nodes_; ++n) s.add_vertex({{first_node() + n, 1.0}});
  for (int c = 0; c < couplings_.size(); ++c)
    s.segments.push_back({couplings_.group(c)[0] - first_node(), couplings_.group(c)[1] - first_node(), props_.contact_radius});
  return s;
}

}  // namespace tendril::beam
