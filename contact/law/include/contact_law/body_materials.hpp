#pragma once
// The contact material of each body an interaction covers: the interaction's own
// `material.E` / `material.nu` (one value, or one per body in `bodies` order) when the scene
// gives material.E, else each body's element (Element::contact_material()), with material.nu
// (its default) where the element knows no Poisson's ratio. A body with neither is an input
// error naming the interaction and the body.
#include <string>
#include <vector>

#include <tendril/interaction.hpp>

#include "contact_law/hertz.hpp"

namespace tendril::contact_law {

std::vector<Elastic> body_materials(const Params& p, const std::vector<BodyRef>& bodies,
                                    const std::string& E_key = "material.E", const std::string& nu_key = "material.nu");

}  // namespace tendril::contact_law
