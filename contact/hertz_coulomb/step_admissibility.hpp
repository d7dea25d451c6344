#pragma once
// Whether one pair's motion over a step may be accepted (the interaction's inadmissible()):
// the integrators refuse and shrink a converged step in which a contact penetrates deeper than
// a fraction of the thinner primitive, or in which a primitive passes through another.
//
// With offset o (contact below distance o: r_a + r_b, r + h/2, (h_a + h_b)/2), the allowed
// overlap delta_max = max_penetration * min(r, h) and the allowed deepening per step
// delta_step = max_deepening * min(r, h) of the pair's two primitives:
//  - depth: the trial overlap delta1 may exceed delta_max only by deepening at most delta_step
//    from the step's starting overlap delta0: refused when delta1 > max(delta_max, delta0 +
//    delta_step). A jump into deep contact (an impact taken in too long a step) is refused and
//    retried shorter; a contact that the law's own equilibrium presses deeper than delta_max (a
//    soft contact under a growing load) gets there by steps of at most delta_step, instead of
//    every step being refused however short (a deadlock: the equilibrium itself lies deeper).
//    A pair already deeper than delta_max at the start (a deep initial overlap) is pushed
//    apart, never refused for where it started.
//  - tunnelling (vertices moving linearly from the committed to the trial positions): the
//    distance must not come down to o - max(delta_max, delta0 + delta_step) at any time of the
//    step (conservative advancement, ccd.hpp), nor, for a pair deeper than delta_max at the
//    start, to half its starting distance. Passing through (distance 0 on the way) is therefore
//    always caught, however thin the sheet and however far apart both ends of the step are.
#include <optional>
#include <string>

#include "closest_pair.hpp"
#include "hertz.hpp"

namespace tendril::hertz_coulomb {

struct StepRule {
  double max_penetration = 0.5;  // fraction of min(r, h); in (0, 1)
  double max_deepening = 0.05;   // fraction of min(r, h) a step may deepen beyond max_penetration; >= 0
  bool tunnelling = true;        // the swept test
};

// x0, x1: the pair's vertices (pair_contact.hpp's order) at the step's start and at the trial.
// min_size: min(r, h) over the pair's two primitives (a capsule's r, a sheet triangle's h).
// The reason the motion is refused, or none.
std::optional<std::string> pair_inadmissible(PairType type, const Vec3* x0, const Vec3* x1, double offset, double min_size,
                                             const StepRule& rule);

// True when the pair cannot come within `offset` during the step: every point of a primitive
// moves at most as far as its fastest vertex, so a pair whose vertices' boxes lie farther apart
// at the start than offset plus twice that motion stays out of contact, and pair_inadmissible
// has nothing to refuse. A cheap test that lets the model skip most candidates.
bool pair_out_of_reach(PairType type, const Vec3* x0, const Vec3* x1, double offset);

}  // namespace tendril::hertz_coulomb
