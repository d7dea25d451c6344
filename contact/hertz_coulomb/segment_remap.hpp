#pragma once
// Where a capsule went when its body inserted nodes (growth by injection, Element::remesh):
// capsules are named by their two end nodes, so a capsule is found again by its node pair,
// or, when a node was inserted between its ends, as the chain of new capsules from its first
// end through inserted nodes (>= old_num_nodes) to its second. The contact model then moves
// a contact's friction history to the piece its contact point lies on.
#include <array>
#include <vector>

namespace tendril::hertz_coulomb {

// For every old capsule (its end nodes), the indices of the new capsules that make it up, in
// order from its first end: one index when it is unchanged (possibly renumbered), several
// when it was split, none when it cannot be found (it was removed or turned around).
std::vector<std::vector<int>> remap_segments(const std::vector<std::array<int, 2>>& old_nodes,
                                             const std::vector<std::array<int, 2>>& new_nodes, int old_num_nodes);

}  // namespace tendril::hertz_coulomb
