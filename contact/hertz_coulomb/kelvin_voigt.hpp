#pragma once
// The Kelvin–Voigt dashpot of the shared contact law (contact/law), under this plugin's names.
#include <contact_law/kelvin_voigt.hpp>

namespace tendril::hertz_coulomb {

using contact_law::Damping;
using contact_law::damping_coefficient;
using contact_law::damping_restitution;
using contact_law::kelvin_voigt;
using contact_law::no_damping;
using contact_law::NormalForce;
using contact_law::restitution_alpha;
using contact_law::restitution_of_alpha;

}  // namespace tendril::hertz_coulomb
