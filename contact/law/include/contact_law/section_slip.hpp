#pragma once
// Friction at the surfaces of rotating sections (beam nodes): the slip of a contact is the
// relative motion of the two bodies' MATERIAL surface points that touch, not of their centre
// lines. A beam section of radius r whose centre is x_k touches through its surface point
// x_k + rho_k m_k, with m_k = dR_k n0: n0 the contact normal lagged at the step's beginning,
// dR_k the section's rotation since then (R_k R_k0^T), and rho_k = -r_a on body a (its surface
// faces b, against n0, which points from b towards a) and +r_b on body b. With the contact's
// weights c_k over its vertices (positive on a, negative on b) the slip point is
//   x_slip = sum_k c_k x_k + sum_k a_k m_k,   a_k = c_k rho_k,
// so a section that rolls (its surface point at rest while the centre moves by omega x rho m)
// does not slip. Vertices without rotations (sheets, trusses) have a_k = 0: their slip is that
// of the middle surface or centre line.
//
// The friction force f (on body a) acts at those surface points, so it exerts the moment
//   M_k = a_k m_k x f
// on vertex k's rotation (the virtual work of f on dx_slip, with the spatial rotation increment
// e: dm_k/de_k = e_k x m_k). Its tangent (K = -d(force, moment)/d(x, e), T = d f/d x_slip,
// T_y = d f/d y for the exact form whose normal follows the centre lines y = sum_k c_k x_k):
//   K_xe[k][l] =  c_k a_l T [m_l]x                       (-d F_k / d e_l)
//   K_ex[k][l] = -a_k c_l [m_k]x (T + T_y)               (-d M_k / d x_l)
//   K_ee[k][l] =  a_k a_l [m_k]x T [m_l]x - d_kl a_k [f]x [m_k]x   (-d M_k / d e_l).
// The last term (m_k turning with e_k under f) is not symmetric; the lagged form, whose force
// derives from a potential on the rotations, takes its symmetric part (the skew rest is the
// rotation chart's, as for any moment: tendril/conformance.hpp).
#include <vector>

#include <Eigen/Core>

#include "contact_law/friction.hpp"

namespace tendril::contact_law {

// One vertex of a contact on a body with rotations.
struct SectionPoint {
  bool rotates = false;
  double arm = 0;             // a_k = c_k rho_k
  Vec3 m = Vec3::UnitZ();     // dR_k n0
};

// m = dR n0 with dR = R(q) R(q0)^T, q and q0 unit quaternions [w, x, y, z].
Vec3 turned_normal(const double* q, const double* q0, const Vec3& n0);

// sum_k a_k m_k over the rotating vertices (add to the centre lines' relative position).
Vec3 section_offset(const SectionPoint* p, int n);

struct SectionTerms {
  Eigen::VectorXd moment;  // 3 n: M_k on each vertex's rotation (zero where it does not rotate)
  Eigen::MatrixXd K_xe, K_ex, K_ee;  // 3n x 3n each, as above
};

// c: the vertices' weights; symmetric: the lagged form (symmetric part of the last term).
SectionTerms section_terms(const double* c, const SectionPoint* p, int n, const FrictionResult& f, bool symmetric);

}  // namespace tendril::contact_law
