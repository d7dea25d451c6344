#pragma once
// A valid dense packing of a ring filament inside a sphere sheet: one closed double spiral
// that covers the whole sphere in a single layer, coils a set distance apart, nowhere
// crossing itself.
//
// Two interleaved arms wind about z from pole to pole (arm 1 north to south, arm 2 at the
// longitude plus pi, south to north); at each pole they meet in an S through the pole. The
// arms' longitude grows as dlambda/dphi = (a/c) rho / sqrt(rho^2 + c^2), rho = a sin(phi),
// c = d / pi: far from the poles an Archimedean spiral whose neighbouring coils are d apart
// normal to the coil (not just along the meridian), near the poles Fermat's spiral, whose
// double S through the pole is smooth. Length about 4 pi a^2 / d.
#include <array>
#include <vector>

namespace bench {

using Vec = std::array<double, 3>;

// n points equally spaced in arclength along the closed double spiral on the sphere of
// radius a with coil spacing d (normal to the coils, on that sphere), as unit directions;
// `length` gets the curve's length on that sphere.
std::vector<Vec> double_spiral(int n, double a, double d, double& length);

// Places each direction w at t w inside a closed convex triangulated surface (vertices,
// triangles) so that t w lies `clearance` below the plane of the triangle the ray along w
// hits: a filament's centre line at clearance r + h/2 - overlap from a sheet's middle surface.
std::vector<Vec> place_below_surface(const std::vector<Vec>& directions, const std::vector<Vec>& vertices,
                                     const std::vector<std::array<int, 3>>& triangles, double clearance);

}  // namespace bench
