#pragma once
// Two capsules are a point contact when they cross and a line contact when they lie side by
// side, as strands of a folded bundle do. A single closest-point law between two nearly parallel
// segments puts the whole force at whichever end is nearer, so it jumps from one end node to the
// other as the pair tilts through parallel, and Newton cycles on that kink (as it did for a
// capsule lying on a sheet, capsule_line.hpp). A chain of samples, the line law, is smooth there
// but wrong across: two crossing capsules touch over a patch much shorter than the samples'
// spacing, so its force would ripple with where the crossing falls between samples.
//
// The law is a blend in the angle between the centre lines:
//   E = (1 - beta) E_point + beta E_line,
// beta a C² step in sin² of the angle: 1 below parallel_degrees, 0 above crossing_degrees. The
// point law is Hertz's crossed cylinders (R* = sqrt(r_a r_b), hertz.hpp). The line law samples
// each capsule at most its radius apart, ends included (capsule_line.hpp's rule), every sample a
// Hertz sphere of that capsule's radius against the other capsule, and takes half of each side's
// sum, so it is symmetric in the two capsules and a chain of L/r spheres per length either way.
// A sphere of radius r_s on a cylinder of radius r_c has the principal relative radii
// r_s r_c / (r_s + r_c) and r_s (Johnson, Contact Mechanics, §4.2), R* their geometric mean:
// r / sqrt(2) for equal radii. The blending term (E_line - E_point) d beta adds a torque inside
// the band, exact in the force and the tangent; the band's width sets how large it is.
#include <Eigen/Core>

#include "closest_pair.hpp"

namespace tendril::hertz_coulomb {

inline constexpr double parallel_degrees = 3.0, crossing_degrees = 10.0;

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

// beta and its gradient and Hessian in the pair's vertices (a0 a1 b0 b1); 0 for a degenerate
// (zero-length) capsule.
struct CapsuleBlend {
  double beta = 0;
  Vec12 gradient = Vec12::Zero();
  Mat12 hessian = Mat12::Zero();
};
CapsuleBlend capsule_blend(const Vec3* x, bool with_hessian = true);
double capsule_blend_value(const Vec3* x);

// R* of a sample sphere of radius r_sphere against a cylinder of radius r_cylinder.
double sample_radius(double r_sphere, double r_cylinder);

// The sample at parameter s of capsule a (x0 x1) against segment b (x2 x3), and the sample at s
// of capsule b against segment a, both in the pair's vertex order with x = p_a - p_b.
ClosestPair sample_on_a(double s, const Vec3* x);
ClosestPair sample_on_b(double s, const Vec3* x);

}  // namespace tendril::hertz_coulomb
