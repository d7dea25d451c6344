#pragma once
// Kinetic energy of one body, T = 1/2 v^T M v, from the element's local mass blocks and the
// state's velocities (angular velocities for rotational DOFs, in the chart the element's
// mass() uses). System energy parts hold only potentials, so a dynamics run needs this to
// show energy balance.
#include <tendril/element.hpp>
#include <tendril/state.hpp>

namespace tendril::analyses {

// 0 when the element has no mass or the state carries no velocities.
double kinetic_energy(Element& element, const StateView& state);

}  // namespace tendril::analyses
