// Growth by injection: the injection element (the one starting at the site) takes the whole
// growth of the reference length; between steps, when it exceeds twice the element size h,
// it is split into itself (length L - h, still at the site) and a new element of length h
// behind it. The new node is put on the element's current centreline as a rod of constant
// strain would have it: its triad R(xi) = R_a exp(xi Omega), Omega = log(R_a^T R_b) (constant
// curvature and twist), its position on the curve whose tangent is R(xi) e1, scaled so that
// it ends at x_b. A segment bent uniformly is split without changing its bending and torsion
// energy (both halves keep its curvature and twist, and their lengths add up); see
// docs/reissner-beam.md, "Growth by injection".
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include <tendril/error.hpp>

#include "reissner_beam_element.hpp"

namespace tendril::beam {
namespace {

// G(xi) e1 with G(xi) = int_0^xi exp(s K) ds, K = skew(Omega): the chord direction (times
// length) of a rod of constant Darboux vector Omega from s = 0 to xi, in the frame at s = 0.
Vec3 arc_chord(const Vec3& omega, double xi) {
  const double th = omega.norm();
  const Mat3 K = skew(omega);
  double c1, c2;  // (1 - cos(xi th)) / th^2, (xi th - sin(xi th)) / th^3
  if (th * xi < 1e-4) {
    const double x2 = xi * xi, t2 = th * th;
    c1 = x2 / 2 - t2 * x2 * x2 / 24;
    c2 = x2 * xi / 6 - t2 * x2 * x2 * xi / 120;
  } else {
    c1 = (1 - std::cos(xi * th)) / (th * th);
    c2 = (xi * th - std::sin(xi * th)) / (th * th * th);
  }
  const Mat3 G = xi * Mat3::Identity() + c1 * K + c2 * K * K;
  return G.col(0);
}

void to_quat(const Mat3& R, double* q) {
  Eigen::Quaterniond e(R);
  e.normalize();
  q[0] = e.w(), q[1] = e.x(), q[2] = e.y(), q[3] = e.z();
}

}  // namespace

NewNode ReissnerBeamElement::split_injection_cell(const StateView& s, int k, double L, const std::vector<NewNode>& added) {
  const double h = props_.injection->element_size;
  const int c = injection_cells_[k];
  // The new node: the part at the site keeps injecting (L - h), the far part is a new element
  // of length h. xi is the new node's place from the cell's first node.
  const bool site_first = site_end_[k] == 0;
  const double xi = site_first ? (L - h) / L : h / L;
  const int la = cells_[2 * c], lb = cells_[2 * c + 1];
  // Global nodes in the view, or nodes added by this remesh (not yet in the model).
  const int in_view = s.num_nodes;
  auto node = [&](int local, Vec3& x, Mat3& R, Vec3& X, Mat3& Q, const double*& v, const double*& a) {
    const int g = first_node() + local;
    if (g < in_view) {
      x = Vec3(s.pos(g)[0], s.pos(g)[1], s.pos(g)[2]);
      X = Vec3(s.ref_pos(g)[0], s.ref_pos(g)[1], s.ref_pos(g)[2]);
      R = quat_to_matrix(s.rot(g));
      Q = quat_to_matrix(s.ref_rot(g));
      v = s.v ? s.v + s.node_first_dof[g] : nullptr;
      a = s.a ? s.a + s.node_first_dof[g] : nullptr;
    } else {
      const NewNode& p = added.at(g - in_view);
      x = Vec3(p.x[0], p.x[1], p.x[2]);
      X = Vec3(p.X[0], p.X[1], p.X[2]);
      R = quat_to_matrix(p.q);
      Q = quat_to_matrix(p.Q);
      v = p.v;
      a = p.a;
    }
  };
  Vec3 xa, xb, Xa, Xb;
  Mat3 Ra, Rb, Qa, Qb;
  const double *va, *vb, *aa, *ab;
  node(la, xa, Ra, Xa, Qa, va, aa);
  node(lb, xb, Rb, Xb, Qb, vb, ab);

  NewNode n;
  const Vec3 omega = rotation_log(Ra.transpose() * Rb);
  to_quat(Ra * rotation_exp(xi * omega), n.q);
  const Vec3 w1 = Ra * arc_chord(omega, 1.0), wx = Ra * arc_chord(omega, xi);
  const double scale = w1.norm() > 0 ? (xb - xa).norm() / w1.norm() : 0.0;
  const Vec3 x = xa + xi * (xb - xa) + scale * (wx - xi * w1);
  const Vec3 omega0 = rotation_log(Qa.transpose() * Qb);
  to_quat(Qa * rotation_exp(xi * omega0), n.Q);
  const Vec3 X = Xa + xi * (Xb - Xa);
  for (int k = 0; k < 3; ++k) n.x[k] = x[k], n.X[k] = X[k];
  // Velocities and accelerations (spatial angular ones included) interpolated linearly.
  for (int k = 0; k < 6; ++k) {
    n.v[k] = va && vb ? (1 - xi) * va[k] + xi * vb[k] : 0.0;
    n.a[k] = aa && ab ? (1 - xi) * aa[k] + xi * ab[k] : 0.0;
  }

  // [a, b] becomes [a, n], [n, b] (cell c + 1), in order along the centreline.
  const int ln = num_nodes_++;
  cells_[2 * c + 1] = ln;
  cells_.insert(cells_.begin() + 2 * (c + 1), {ln, lb});
  mesh_length_.insert(mesh_length_.begin() + c + 1, h);
  if (!site_first) mesh_length_[c] = h;  // the new element is [a, n]; [n, site] injects
  offset1_.insert(offset1_.begin() + c + 1, Mat3::Identity());
  offset2_.insert(offset2_.begin() + c + 1, Mat3::Identity());
  grows_.insert(grows_.begin() + c + 1, false);
  for (int& ic : injection_cells_)
    if (ic > c || (ic == c && !site_first)) ++ic;
  fixed_length_ += h;
  return n;
}

std::vector<NewNode> ReissnerBeamElement::remesh(const StateView& s) {
  std::vector<NewNode> added;
  if (!props_.injection) return added;
  const double h = props_.injection->element_size;
  // The injection elements have one length; they are split together.
  // The length before this round of splits, for all of them (each split moves h into the rest).
  for (double L; (L = reference_length(injection_cells_[0], s.t)) > 2 * h;)
    for (int k = 0; k < int(injection_cells_.size()); ++k) added.push_back(split_injection_cell(s, k, L, added));
  if (!added.empty()) build_couplings();
  return added;
}

std::vector<double> ReissnerBeamElement::save_history() const {
  if (num_nodes_ == mesh_nodes_) return {};
  // [nodes, cells, fixed length, injection cells (2), cells (2 each), lengths]; integers are
  // exact as doubles.
  std::vector<double> h{double(num_nodes_), double(num_cells()), fixed_length_};
  for (int k = 0; k < 2; ++k) h.push_back(k < int(injection_cells_.size()) ? injection_cells_[k] : -1);
  h.insert(h.end(), cells_.begin(), cells_.end());
  h.insert(h.end(), mesh_length_.begin(), mesh_length_.end());
  return h;
}

void ReissnerBeamElement::load_history(const std::vector<double>& h) {
  if (h.empty()) return;  // nothing inserted (a fresh body stays as built)
  if (!props_.injection || h.size() < 5 || h.size() != 5 + 3 * std::size_t(h[1]) || int(h[0]) < mesh_nodes_)
    throw Error("reissner_beam body '" + body_name_ + "': the saved mesh does not belong to this body");
  const int nodes = int(h[0]), cells = int(h[1]);
  if (nodes == num_nodes_ && cells == num_cells()) {
    // Same layout (a rejected step's restore): only the committed lengths.
    fixed_length_ = h[2];
    return;
  }
  if (cells - mesh_cells_ != nodes - mesh_nodes_ || cells < num_cells())
    throw Error("reissner_beam body '" + body_name_ + "': the saved mesh does not belong to this body");
  num_nodes_ = nodes;
  fixed_length_ = h[2];
  for (int k = 0; k < int(injection_cells_.size()); ++k) injection_cells_[k] = int(h[3 + k]);
  cells_.assign(h.begin() + 5, h.begin() + 5 + 2 * cells);
  mesh_length_.assign(h.begin() + 5 + 2 * cells, h.end());
  // Inserted cells have the straight reference's identity offsets; the mesh's cells are
  // straight too (injection needs reference: straight), so every cell's offsets are identity.
  offset1_.assign(cells, Mat3::Identity());
  offset2_.assign(cells, Mat3::Identity());
  grows_.assign(cells, false);
  build_couplings();
}

}  // namespace tendril::beam
