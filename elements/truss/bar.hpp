#pragma once
// One St. Venant–Kirchhoff bar: the complete mechanics of a two-node truss element, free of
// any framework type so that it can be read (and tested) on its own.
//
// Kinematics: d = x_b - x_a is the current bar vector, l = |d| its length, L the reference
// (stress-free) length. The Green–Lagrange axial strain is
//     E = (l² - L²) / (2 L²),
// the second Piola–Kirchhoff stress S = E_mod·E, and the stored energy of the bar
//     W = ½ · E_mod · A · L · E².
// Differentiating (dE/dd = d / L²):
//     g_b = dW/dx_b = (E_mod A E / L) · d = n · d,       g_a = -g_b,
//     K_bb = d g_b / d x_b = (E_mod A / L) · (E · I + d dᵀ / L²)   (geometric + material),
//     K = [ K_bb  -K_bb ; -K_bb  K_bb ]                   (6×6, symmetric).
// n = E_mod A E / L is the force per unit current length ("force density"); the force the bar
// transmits in the current configuration is N = n · l = E_mod A E l / L (positive in tension).
// See e.g. Crisfield, "Non-linear Finite Element Analysis of Solids and Structures", vol. 1,
// ch. 3 (the "total Lagrangian" bar), from which this is re-derived.
#include <cmath>

#include <Eigen/Dense>

namespace tendril::truss {

struct BarResponse {
  double strain = 0.0;      // Green–Lagrange E
  double energy = 0.0;      // W
  double axial_force = 0.0; // N = E_mod A E l / L, tension positive
  Eigen::Matrix<double, 6, 1> gradient;  // [g_a; g_b] = dW/d[x_a; x_b]
  Eigen::Matrix<double, 6, 6> tangent;   // d gradient / d[x_a; x_b]
};

// EA = E_mod · A (N), L2 = squared reference length (m²). Passing the square, computed from
// the reference positions exactly as l² is from the current ones, keeps an undeformed bar
// exactly stress-free (sqrt then squaring would leave a strain of one rounding error).
// Fills gradient/tangent only when asked: energy-only evaluations should not pay for them.
inline BarResponse evaluate_bar(const Eigen::Vector3d& xa, const Eigen::Vector3d& xb, double EA,
                                double L2, bool want_gradient, bool want_tangent) {
  BarResponse r;
  const Eigen::Vector3d d = xb - xa;
  const double L = std::sqrt(L2);
  const double l2 = d.squaredNorm();
  r.strain = (l2 - L2) / (2.0 * L2);
  r.energy = 0.5 * EA * L * r.strain * r.strain;
  const double n = EA * r.strain / L;  // force density
  r.axial_force = n * std::sqrt(l2);
  if (want_gradient) {
    r.gradient.head<3>() = -n * d;
    r.gradient.tail<3>() = n * d;
  }
  if (want_tangent) {
    const Eigen::Matrix3d Kbb =
        n * Eigen::Matrix3d::Identity() + (EA / (L * L2)) * (d * d.transpose());
    r.tangent.topLeftCorner<3, 3>() = Kbb;
    r.tangent.bottomRightCorner<3, 3>() = Kbb;
    r.tangent.topRightCorner<3, 3>() = -Kbb;
    r.tangent.bottomLeftCorner<3, 3>() = -Kbb;
  }
  return r;
}

}  // namespace tendril::truss
