#pragma once
// The hertz_coulomb plugin's samples for the conformance suite (conformance_samples.cpp).
#include <tendril/plugin.hpp>

namespace tendril::hertz_coulomb {

void register_conformance_samples(Registry& r);

}  // namespace tendril::hertz_coulomb
