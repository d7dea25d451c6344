#pragma once
// Ghost vertices beyond the boundary of an open triangle mesh, so that every real triangle
// has a complete one-ring (Cirak & Ortiz 2001). For each boundary edge a->b of a real
// triangle (a, b, c) the ghost triangle (b, a, g) is added with g = a + b - c (the
// parallelogram rule: exact for affine fields), and at every boundary vertex a the ghosts of
// its two boundary edges are joined by the triangle (a, g_in, g_out), which closes a's fan.
// A straight edge of a regular lattice then has regular patches again (valence 6); corners
// become irregular vertices, evaluated exactly like any other.
//
// Consequences along a straight lattice edge, used by the boundary conditions:
//  - holding the edge nodes in a direction makes the limit surface's displacement in that
//    direction vanish along the edge (the ghosts mirror the interior oddly): simply
//    supported / diaphragm;
//  - holding the edge nodes and the first interior row also zeroes the slope: clamped;
//  - holding nothing: free edge.
#include "subdivision_surface.hpp"

namespace tendril::loop_shell {

// Adds ghosts and ghost triangles to `net` (real triangles keep their indices). Throws
// std::invalid_argument for boundaries that are not simple (a vertex on two boundary loops).
void add_boundary_ghosts(ControlNet& net);

}  // namespace tendril::loop_shell
