#pragma once
// The sheet–sheet crossing guard's energy (sheet_pair.hpp) as a sum over the pair's features:
// the barrier of each of the six vertex–face distances and of each of the nine edge–edge
// distances, the latter times a mollifier that fades it out as the two edges become parallel
// (Li et al., "Incremental potential contact", ACM TOG 39, 2020, sections 4.2 and 4.3):
//   E = sum_vf b(d_vf) + sum_ee m(s_ee) b(d_ee),   s = sin^2 of the edges' angle,
//   m(s) = (s / s_0) (2 - s / s_0) for s < s_0, else 1.
// Two triangles that do not intersect come closest at a vertex–face or an edge–edge pair, so
// before they can cross one of these distances goes to zero and its barrier grows without bound;
// where the edges are parallel their distance is not C¹, but there the vertex–face terms hold.
// The guard acted on the triangle–triangle distance before, the minimum over the same fifteen
// pairs, whose gradient jumps where the nearest pair switches: at strength 100 Newton cycled on
// that jump (residual stuck at 2e-1 of the force scale, dt down to 5e-8 s) in the Fig. 5 run
// sigma = 30, gamma = 1e4, eps = 1e3 at t = 0.6136 s (repro/README.md). Each term is C¹ (C² but
// where its closest points change region), so the sum is.
#include <Eigen/Core>

#include "closest_pair.hpp"
#include "deep_barrier.hpp"

namespace tendril::hertz_coulomb {

// sin^2 of the angle below which an edge–edge term is faded out (IPC's 1e-3, there relative to
// the rest lengths; here to the current ones, so it needs no reference geometry).
inline constexpr double guard_parallel_band = 1e-3;

struct GuardResult {
  bool active = false;
  double energy = 0;
  double normal_force = 0;  // sum of the terms' barrier forces (for the records and friction)
  double deepest = 0;       // offset - the smallest acting distance
  Eigen::VectorXd force;    // -dE/dx on the six vertices (18)
  Eigen::MatrixXd stiffness;  // d^2E/dx^2 (18 x 18)
};

// x: a0 a1 a2 b0 b1 b2 (the pair's vertex order); k the pair's Hertz constant, offset its
// contact distance. Terms beyond guard.reach add nothing.
GuardResult crossing_guard(const DeepBarrier& guard, double k, double offset, const Vec3* x);

// The mollifier's measure for edges x0-x1 and x2-x3: s = 1 - (ea.eb)^2 / (|ea|^2 |eb|^2),
// with its gradient (12) and Hessian (12 x 12) in x0 x1 x2 x3. Exposed for the tests.
struct ParallelMeasure {
  double s = 0;
  Eigen::Matrix<double, 12, 1> gradient;
  Eigen::Matrix<double, 12, 12> hessian;
};
ParallelMeasure parallel_measure(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3);

}  // namespace tendril::hertz_coulomb
