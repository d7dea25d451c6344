#pragma once
// Pointwise Kirchhoff-Love energy of a St. Venant-Kirchhoff sheet (the paper's U_s,
// Supplementary Note 1) and its first and second derivatives with respect to the surface
// derivative vectors z = [x, a_1, a_2, a_1,1, a_2,2, a_1,2] (18 numbers).
//
//   W = 1/2 [ alpha_ab C^abgd alpha_gd + h^2/12 beta_ab C^abgd beta_gd ] dA_ref
//   alpha_ab = (a_ab - abar_ab)/2,  beta_ab = bbar_ab - b_ab,  b_ab = a_a,b . n
//   C^abgd = K (nu abar^ab abar^gd + (1-nu)/2 (abar^ag abar^bd + abar^ad abar^bg)),
//   K = E h / (1 - nu^2).
// The element chains these derivatives to control points: every entry of z is a linear
// combination of control points with the shape functions N, N_,1, N_,2, N_,11, N_,22, N_,12.
#include <Eigen/Dense>

namespace tendril::loop_shell {

using Vec3 = Eigen::Vector3d;
using Vec18 = Eigen::Matrix<double, 18, 1>;
using Mat18 = Eigen::Matrix<double, 18, 18>;

// Voigt form of C^abgd for strains [e_11, e_22, 2 e_12] given the reference metric
// a_11, a_22, a_12 (covariant).
Eigen::Matrix3d voigt_elasticity(double K, double nu, const Eigen::Vector3d& a_cov);

struct SurfacePoint {
  Vec3 x, a1, a2, a11, a22, a12;  // position and its parameter derivatives
};

// Reference (stress-free) data at one quadrature point.
struct ReferencePoint {
  Eigen::Vector3d metric;     // abar_11, abar_22, abar_12
  Eigen::Vector3d curvature;  // bbar_11, bbar_22, bbar_12
  Eigen::Matrix3d C;          // voigt_elasticity of the metric (membrane, units of K)
  double weight = 0.0;        // quadrature weight * |abar_1 x abar_2|
};

struct PointEnergy {
  double membrane = 0.0, bending = 0.0;
  Vec18 gradient = Vec18::Zero();
  Mat18 hessian = Mat18::Zero();
};

// The point Hessian in two parts that hold all its non-zeros:
//  - rows: the rows of a_1 and a_2 (z entries 3..8), 6 x 18;
//  - the block among the second derivatives r = (a_1,1, a_2,2, a_1,2), which is
//    normal_block(k, l) n n^T (the bending strains depend on r_k only through r_k . n).
// No other term couples x, a_1,1, a_2,2, a_1,2 among themselves (the energy depends on x only
// through the pressure's x . (a_1 x a_2)), so H = rows on 3..8, their transposes in columns
// 3..8, and the normal block on 9..17.
using HessianRows = Eigen::Matrix<double, 6, 18>;
struct PointRows {
  double membrane = 0.0, bending = 0.0;
  Vec18 gradient = Vec18::Zero();
  HessianRows rows = HessianRows::Zero();
  Eigen::Matrix3d normal_block = Eigen::Matrix3d::Zero();
  Vec3 normal = Vec3::Zero();
};
// Adds the full 18 x 18 Hessian of p to H.
void add_full_hessian(const PointRows& p, Mat18& H);

// Adds the membrane and bending energy (times ref.weight) and, if asked, their derivatives.
void add_kirchhoff_love(const SurfacePoint& p, const ReferencePoint& ref, double thickness,
                        bool gradient, bool hessian, PointEnergy& out);
// The same with only the a_1, a_2 rows of the Hessian (what the element's tangent needs).
void add_kirchhoff_love(const SurfacePoint& p, const ReferencePoint& ref, double thickness,
                        bool gradient, bool hessian, PointRows& out);

// Membrane strains alpha_ab and bending strains beta_ab (covariant) at a point.
struct Strains { Eigen::Vector3d membrane, bending; };  // [11, 22, 12]
Strains strains(const SurfacePoint& p, const ReferencePoint& ref);

// The curvature b_ab = a_a,b . n of a surface point ([11, 22, 12]).
Eigen::Vector3d curvature(const SurfacePoint& p);

// Adds -scale * x . (a_1 x a_2) / 3 (times weight) and derivatives: the pressure potential
// -p V of a closed surface, V = 1/3 \int x . n dA, summed over elements.
// Returns the volume contribution weight * x . (a_1 x a_2) / 3.
double add_pressure(const SurfacePoint& p, double pressure, double weight, bool gradient,
                    bool hessian, Vec18& g, Mat18& H);
// The same with only the a_1, a_2 rows of the Hessian.
double add_pressure(const SurfacePoint& p, double pressure, double weight, bool gradient,
                    bool hessian, Vec18& g, HessianRows& rows);

}  // namespace tendril::loop_shell
