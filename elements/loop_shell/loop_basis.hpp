#pragma once
// Loop's quartic box-spline basis on a regular patch: the limit surface over one triangle
// whose three vertices have valence 6 is a quartic polynomial of the 12 control points of
// the triangle's one-ring (Stam 1998; Cirak, Ortiz & Schröder 2000, Appendix).
//
// Parametrization: barycentric (u, v, w), u = 1 - v - w; the element's parameters are
// theta1 = v, theta2 = w. Control-point numbering (0-based) by lattice position
// p = i*(P6 - P3) + j*(P7 - P3) with the element triangle (P3, P6, P7):
//   0:(0,-1) 1:(-1,0) 2:(1,-1) 3:(0,0) 4:(-1,1) 5:(2,-1)
//   6:(1,0)  7:(0,1)  8:(-1,2) 9:(2,0) 10:(1,1) 11:(0,2)
#include <array>

namespace tendril::loop_shell {

constexpr int kRegularPatchSize = 12;

// Values and parameter derivatives of the 12 basis functions at (v, w).
struct RegularBasis {
  std::array<double, 12> N{};
  std::array<double, 12> N_1{}, N_2{};              // d/dtheta1, d/dtheta2
  std::array<double, 12> N_11{}, N_22{}, N_12{};    // second derivatives
};

RegularBasis regular_basis(double v, double w);

// Lattice coordinates of the 12 control points (see the table above).
extern const std::array<std::array<int, 2>, 12> kRegularLattice;

}  // namespace tendril::loop_shell
