#pragma once
// Anisotropic in-plane growth of the reference (stress-free) surface.
//
// At each quadrature point the growth acts in an orthonormal tangent frame (e1, e2): e1 is a
// given spatial direction projected onto the reference tangent plane, e2 = n x e1. Growth by
// g1 along e1 and g2 along e2 maps the reference tangent vectors A_a to G A_a with
// G = g1 e1 e1 + g2 e2 e2, so the grown metric is
//     abar'_ab = g1^2 (A_a . e1)(A_b . e1) + g2^2 (A_a . e2)(A_b . e2),
// the area element grows by g1 g2, and C^abgd follows from abar'. The natural curvature, in
// the frame (M_ai = A_a . e_i, bbar = M B M^T), scales with the growth of the directions it
// bends: bbar' = M (G B + B G)/2 M^T. This reduces to the isotropic rule (bbar -> s bbar) for
// g1 = g2 = s and keeps a cylinder grown along its axis or around it a stress-free cylinder of
// the grown length or radius (exactly for a true cylinder; on a limit surface, which is a
// cylinder only up to O(h^2), to that order). Where principal curvature and growth
// directions differ the rule is a modelling choice: growth that is not a similarity of the
// surface is in general incompatible, and the grown sheet carries residual stress, which is
// what drives growth-induced buckling.
#include "kirchhoff_love.hpp"

namespace tendril::loop_shell {

struct GrowthFrame {
  double M[2][2];  // M[a][i] = A_a . e_i
};

// The frame of a reference point with tangent vectors a1, a2 for the spatial growth
// direction d. Returns false when d is (numerically) normal to the surface there.
bool growth_frame(const Vec3& a1, const Vec3& a2, const Vec3& d, GrowthFrame& frame);

// The reference point grown by g1 along e1 and g2 along e2 (K, nu: membrane modulus and
// Poisson ratio, for the elasticity tensor of the grown metric).
ReferencePoint grown_reference(const ReferencePoint& r, const GrowthFrame& f, double g1, double g2, double K,
                               double nu);

}  // namespace tendril::loop_shell
