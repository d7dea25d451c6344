#pragma once
// A capsule against the sheet is a line contact, not a point: a filament lying on a sheet
// touches it along its length. The capsule is sampled at material points at most its radius
// apart, ends included (the trapezoidal rule: its end samples carry half weight, and the two
// capsules that share a node share that node's weight), and each sample is a Hertz sphere of the
// capsule's radius against the sheet's middle surface, weighted by its share of the capsule's
// length over the radius: a chain of Hertz spheres of radius r spaced r apart, independent of the
// mesh. (The spacing is a modelling choice, like R*: Hertz has no closed form for the approach of
// a cylinder pressed on a plate along its length. One sphere per diameter, touching beads, was
// tried first; it let the paper's ring sink into its soft sheet (E_s = 1e5 Pa) by 0.12 r already
// at first contact, against 0.07 r with one per radius.)
//
// Why: the distance between a segment and a triangle is the smaller of its two ends' when the
// segment lies over the face, so a single-point law has a kink where the two ends are equally
// deep (a ring resting on a sheet), and Newton cycles on it. The samples' energy is smooth as
// the capsule tilts, slides or rolls, and a sample's overlap grows from zero as it enters the
// contact (δ^{5/2}), so the sum is C¹ everywhere.
//
// Each (capsule, triangle) pair sums its own samples, as each pair was one contact before: a
// sample near a triangle's edge or vertex is counted by every triangle within reach of it, so
// the line's stiffness there is up to the number of those triangles times its stiffness over a
// face (on the inside of a curved sheet, where a filament inside it presses). A sample assigned to
// its one nearest triangle counts once, but that minimum has a kink where two triangles are
// equally near (the bisector of a concave edge), and the static ring-in-sheet scene's Newton
// iteration stalled on it; a smooth partition of the samples over the triangles (weights that
// need a coupling group per capsule) is the way to count once without the kink.
#include "closest_pair.hpp"

namespace tendril::hertz_coulomb {

inline constexpr int max_capsule_pieces = 15;  // samples: pieces + 1 (ends included)

// Fixed at the step's beginning: how the capsule is sampled.
struct CapsuleSampling {
  int pieces = 0;      // equal pieces; the samples are their ends, 0 ... pieces
  double beads = 0;    // the capsule's length over its radius, L/r: the samples' weights sum to it
  int samples() const { return pieces > 0 ? pieces + 1 : 0; }
  double parameter(int q) const { return double(q) / pieces; }
  double weight(int q) const { return (q == 0 || q == pieces ? 0.5 : 1.0) * beads / pieces; }
};

// Pieces at most the radius long, at least 2 (so a tilting capsule's load moves smoothly
// between its ends), at most max_capsule_pieces.
CapsuleSampling capsule_sampling(double length, double radius);

// Sample at parameter s of capsule x0-x1 against triangle x2 x3 x4, in the pair's vertex order
// (a0 a1 t0 t1 t2): weights (1 - s, s) on the capsule's ends.
ClosestPair sample_triangle(double s, const Vec3* x);

}  // namespace tendril::hertz_coulomb
