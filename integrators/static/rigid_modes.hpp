#pragma once
// Free rigid motions of a static problem. A body that supports, ties and interactions leave
// free to translate or rotate has a singular stiffness matrix: Cholesky fails, or (worse) the
// solve returns a displacement with an arbitrary rigid part. Before the first solve the six
// infinitesimal rigid motions of the current node positions (translations, and rotations
// u = w x (x - c), theta = w at rotational DOFs) are tested: the combinations the constrained
// DOFs and ties allow, and among them those the assembled tangent does not resist
// (z^T K z at round-off level), are free.
#include <string>
#include <vector>

#include <tendril/system.hpp>

namespace tendril::statics {

// The free motions, named: "translation along x", "rotation about the axis along z through
// (0, 0, 0)", ...; empty when every rigid motion is resisted. Reads the tangent the system
// last assembled (call after evaluate(true)).
std::vector<std::string> free_rigid_motions(const System& sys);
// Throws Error "static: the stiffness matrix is singular: translation along x is not
// constrained (...)" when free_rigid_motions() finds any.
void refuse_free_rigid_motions(const System& sys);

}  // namespace tendril::statics
