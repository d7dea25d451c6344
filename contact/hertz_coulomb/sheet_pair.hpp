#pragma once
// Two sheet triangles touch over an area, not at a point. The triangle–triangle distance is the
// minimum over six vertex–face and nine edge–edge pairs, so its gradient jumps where the closest
// feature pair switches (two sheets lying on each other are exactly there), and a single
// closest-point law put the whole force on whichever feature was nearer: Newton cycled on that
// kink (the paper's ring in a level-2 sheet, whose coarse sheet touches itself, stalled at
// t = 0.8256 s). As for a capsule on a sheet (capsule_line.hpp) the law is a sum of samples
// instead: fixed quadrature points of each triangle (barycentric points, weights summing to 1),
// each a Hertz contact against the other triangle by the point–triangle distance, which is C¹
// while it is positive; half of each side's sum, so the law is symmetric in the two triangles:
//   E = 1/2 sum_{q on a} w_q E(delta_q) + 1/2 sum_{q on b} w_q E(delta_q),
// E Hertz's energy plus the deep barrier (deep_barrier.hpp), both proportional to k. Every
// sample's overlap enters from zero, so the sum is C¹ in the vertices (but for the guard below,
// where it acts). Two parallel aligned
// triangles at uniform overlap delta carry k delta^(3/2), the single point's (R* = sqrt(h_a h_b)/2
// is kept: hertz.hpp).
//
// The samples include the vertices and the edges' midpoints: with six points inside the face
// (Dunavant's degree-4 rule, tried first) the level-2 ring-in-sheet run went on to t = 1.0923 s
// and stopped there (dt below dt_min, 47 refusals) on two triangles 13 degrees apart whose middle
// surfaces had met on a line near their edges, between the edges and the outer samples, every
// sample still 0.16 mm (h/3) from the other plane: no sample's deep barrier saw it. The whole
// barrier (from h/2) on the triangle–triangle distance instead stops that, but brings back the kink in deep contact
// (Newton cycled at t = 0.9656 s). A straight edge comes closest to a plane at an end, so vertex
// samples stop an edge dipping through a face. What is left is an edge passing through the other
// triangle near its edge: at t = 1.0920 s an edge of one triangle, its end beyond the other's
// edge, pierced the other's face (26 degrees apart, every sample at 0.15 mm or more), and the run
// stopped the same way. So a crossing guard is added: the deep barrier's law on each of the
// two triangles' vertex–face and edge–edge distances, acting only where they come within a tenth
// of the thinner sheet's thickness (crossing_guard.hpp; it was the law on their minimum, the
// triangle–triangle distance, whose kink made Newton cycle once the guard was strong).
// Its strength is guard_strength (deep_barrier.hpp: half way in, that many times Hertz's force
// there). It is a non-penetration barrier, not a material law, and Hertz's constant of a soft
// thin sheet is small: at strength 1 the ring of Fig. 5 at sigma = 30, gamma = 1e4, eps = 100
// (level 3) pressed two facing triangles of its folded sheet (h = 0.15 mm, a 2 mm triangle's edge
// on the other's face) to 1e-10 m apart at l = 1.46, where every step was refused; at 100 the
// same run reaches l = 4 (repro/README.md, phase_diagram). What a strength holds against the
// loads: contact/hertz_coulomb/README.md.
#include <array>

#include "closest_pair.hpp"
#include "deep_barrier.hpp"

namespace tendril::hertz_coulomb {

// A quadrature point of a triangle: barycentric coordinates and weight.
struct SheetSample {
  std::array<double, 3> b;
  double weight;
};

// Seven points of degree 3: the vertices, the edges' midpoints and the centroid, weights summing
// to 1 (a triangle's edge and vertices are sampled, see above).
inline constexpr int sheet_rule_points = 7;
inline constexpr double guard_strength = 100.0;
const std::array<SheetSample, sheet_rule_points>& sheet_rule();

// Sample s of triangle a (x0 x1 x2) against triangle b (x3 x4 x5), and of b against a, both in
// the pair's vertex order with x = p_a - p_b.
ClosestPair sheet_sample_on_a(const SheetSample& s, const Vec3* x);
ClosestPair sheet_sample_on_b(const SheetSample& s, const Vec3* x);

// The crossing guard's barrier for a pair of offset (h_a + h_b)/2 and thinner thickness h_min:
// from middle surfaces h_min / 10 apart.
DeepBarrier sheet_crossing_guard(double offset, double h_min);

}  // namespace tendril::hertz_coulomb
