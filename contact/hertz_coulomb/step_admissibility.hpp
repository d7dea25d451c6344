#pragma once
// Whether one pair's motion over a step may be accepted (the interaction's inadmissible()):
// the integrators refuse and shrink a converged step in which a contact penetrates deeper than
// a fraction of the thinner primitive, or in which a primitive passes through another.
//
// With offset o (contact below distance o: r_a + r_b, r + h/2, (h_a + h_b)/2) and the allowed
// overlap delta_max = max_penetration * min(r, h) of the pair's two primitives:
//  - depth: the trial distance d1 must be at least o - max(delta_max, delta0), delta0 the overlap
//    at the step's start. A pair already deeper than delta_max (a deep initial overlap) may stay
//    as deep as it was but not go deeper: it is pushed apart, never refused for where it started.
//  - tunnelling (vertices moving linearly from the committed to the trial positions): the
//    distance must not come down to o - delta_max at any time of the step (conservative
//    advancement, ccd.hpp), nor, for a pair deeper than that at the start, to half its starting
//    distance. Passing through (distance 0 on the way) is therefore always caught, however thin
//    the sheet and however far apart both ends of the step are.
#include <optional>
#include <string>

#include "closest_pair.hpp"
#include "hertz.hpp"

namespace tendril::hertz_coulomb {

struct StepRule {
  double max_penetration = 0.5;  // fraction of min(r, h); in (0, 1)
  bool tunnelling = true;        // the swept test
};

// x0, x1: the pair's vertices (pair_contact.hpp's order) at the step's start and at the trial.
// min_size: min(r, h) over the pair's two primitives (a capsule's r, a sheet triangle's h).
// The reason the motion is refused, or none.
std::optional<std::string> pair_inadmissible(PairType type, const Vec3* x0, const Vec3* x1, double offset, double min_size,
                                             const StepRule& rule);

}  // namespace tendril::hertz_coulomb
