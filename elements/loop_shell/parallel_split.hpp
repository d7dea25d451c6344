#pragma once
// Phases for evaluating a body's elements on two threads: in each phase the two lists share
// no node, so both threads hand their blocks to the sink at once (LocalSink::add's
// contract); a barrier separates the phases, and a short remainder runs on one thread.
#include <array>
#include <vector>

#include <tendril/coupling.hpp>

namespace tendril::loop_shell {

struct ParallelPhases {
  std::vector<std::array<std::vector<int>, 2>> phases;
  std::vector<int> serial;
};

// Recursive bisection: sort the elements along the longest extent of their centroids, cut
// in two, and move the elements of the second part that share a node with the first into a
// separator, which is split the same way in the next phase (a band across the body, then a
// few elements where the band crosses its own cut), down to min_size elements. The cut is
// placed so that the two parts have equal size after the separator is taken out. Groups hold
// global node indices; nodes - node_offset index [0, num_nodes). Lists are in element order
// (neighbours share rows of the tangent, which keeps the scatter in cache).
ParallelPhases split_for_two_threads(const CouplingList& groups, int node_offset, int num_nodes,
                                     const std::vector<std::array<double, 3>>& centroid, int min_size,
                                     int max_phases = 4);

}  // namespace tendril::loop_shell
