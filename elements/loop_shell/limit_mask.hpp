#pragma once
// Loop's limit mask: where each control vertex lands on the limit surface, as weights over
// the real nodes (ghost vertices expanded into the real nodes they are made of).
//
// A vertex with a closed fan of valence n goes to (1 - n chi) x_0 + chi sum x_ring with
// chi = 1 / (3 / (8 beta) + n), beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n (Loop 1987;
// Hoppe et al. 1994). A vertex whose fan is open (an edge with `edges: none`) stays a
// control point; it is returned as itself.
#include <utility>
#include <vector>

#include "subdivision_surface.hpp"

namespace tendril::loop_shell {

using Weights = std::vector<std::pair<int, double>>;  // (real node, weight), summing to 1

std::vector<Weights> limit_masks(const ControlNet& net);

}  // namespace tendril::loop_shell
