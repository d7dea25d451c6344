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
//   E = 1/2 sum_{q on a} w_q E_H(delta_q) + 1/2 sum_{q on b} w_q E_H(delta_q).
// Every sample's overlap enters from zero, so the sum is C¹ in the vertices. Two parallel
// triangles at uniform overlap delta carry k delta^(3/2), the single point's (R* = sqrt(h_a h_b)/2
// is kept: hertz.hpp); a vertex of one triangle poking into the other's face, with no sample near
// it, carries nothing (a sheet presents its surface, not its mesh's vertices).
#include <array>

#include "closest_pair.hpp"

namespace tendril::hertz_coulomb {

// A quadrature point of a triangle: barycentric coordinates and weight.
struct SheetSample {
  std::array<double, 3> b;
  double weight;
};

// Dunavant's 6-point rule (degree 4; all points inside, weights summing to 1). Six rather than
// three so that a triangle half over another's edge still has its load spread over its face.
inline constexpr int sheet_rule_points = 6;
const std::array<SheetSample, sheet_rule_points>& sheet_rule();

// Sample s of triangle a (x0 x1 x2) against triangle b (x3 x4 x5), and of b against a, both in
// the pair's vertex order with x = p_a - p_b.
ClosestPair sheet_sample_on_a(const SheetSample& s, const Vec3* x);
ClosestPair sheet_sample_on_b(const SheetSample& s, const Vec3* x);

}  // namespace tendril::hertz_coulomb
