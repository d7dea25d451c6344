#pragma once
// Triangle meshes for shells: the icosphere (icosahedron refined `level` times, nodes pushed
// to the sphere: 20*4^level triangles, 10*4^level + 2 nodes; the 12 icosahedron vertices
// keep valence 5, all others have valence 6). Triangles are counter-clockwise seen from
// outside (outward normals). Node 0 is at the north pole (centre + radius z) and one of its
// neighbours lies in the xz-plane (x > 0), so the xz-plane is a mirror plane of the mesh.
#include <array>
#include <string>

#include <tendril/mesh.hpp>

namespace tendril::loop_shell {

Mesh icosphere(double radius, int level, const std::array<double, 3>& center = {0, 0, 0});

}  // namespace tendril::loop_shell
