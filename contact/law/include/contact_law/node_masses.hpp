#pragma once
// The translational mass each contact point carries, for the restitution form of the
// Kelvin–Voigt dashpot (whose coefficient scales with sqrt(m k); against a rigid wall m* is
// the point's own, between bodies the pair's reduced mass). Node masses are the row sums of the elements' local
// mass matrices; a point's mass is the weighted sum over its nodes.
#include <vector>

#include <tendril/interaction.hpp>

namespace tendril::contact_law {

// Per global node; zero for massless bodies.
std::vector<double> node_masses(const std::vector<BodyRef>& bodies, const StateView& s);

}  // namespace tendril::contact_law
