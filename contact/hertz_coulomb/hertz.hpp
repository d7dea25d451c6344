#pragma once
// Hertz's normal law for hertz_coulomb: the point law itself is the shared contact law
// (contact/law, also used by plugins/rigid_cavity); what is this plugin's own is the effective
// radius R* of each pair type, a modelling choice documented in README.md.
#include <contact_law/hertz.hpp>

namespace tendril::hertz_coulomb {

using contact_law::contact_radius;
using contact_law::effective_modulus;
using contact_law::effective_shear_modulus;
using contact_law::Elastic;
using contact_law::hertz;
using contact_law::hertz_constant;
using contact_law::HertzResponse;
using contact_law::mindlin_tangential_stiffness;

enum class PairType { capsule_capsule, capsule_sheet, sheet_sheet };

// R* of a pair. size_a, size_b: the capsule's radius r or the sheet's thickness h of each side
// (for capsule_sheet, a is the capsule and b the sheet).
//   capsule-capsule: crossed cylinders,   R* = sqrt(r_a r_b)
//   capsule-sheet:   cylinder on a plate, R* = r (the capsule's cross-section on a flat sheet)
//   sheet-sheet:     crossed cylinders of the half thicknesses, R* = sqrt(h_a h_b) / 2
double effective_radius(PairType type, double size_a, double size_b);

}  // namespace tendril::hertz_coulomb
