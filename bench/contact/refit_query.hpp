#pragma once
// The bare candidate search of one step, outside the interaction: the primitives' boxes, a
// refit of the two hierarchies (capsules, sheet triangles) and the pair queries with the
// self-contact exclusion, as the hertz_coulomb search does them with its default settings
// (skin half the smallest r or h/2, filament neighbours within 4 r of arclength, triangles
// sharing a vertex or within 2 h in the reference configuration). It separates that cost from
// what System::begin_step adds per candidate (vertex list, node stencil, lagged data).
#include <cstddef>

#include "tendril/contact_geometry.hpp"

namespace bench {

struct RefitQuery {
  double seconds = 0;  // median process CPU time of boxes + refit + queries
  std::size_t ff = 0, fs = 0, ss = 0;  // candidate pairs per type
};

// geometry: refreshed at the state to search. reps: repetitions (the tree is built first).
RefitQuery time_refit_query(const tendril::ContactGeometry& geometry, int reps);

}  // namespace bench
