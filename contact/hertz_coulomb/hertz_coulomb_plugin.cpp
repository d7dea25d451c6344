#include <string>

#include <tendril/plugin.hpp>

#include "conformance_samples.hpp"
#include "hertz_coulomb_model.hpp"

namespace {

void register_types(tendril::Registry& r) {
  tendril::Schema s;
  s.add("material.E", tendril::ParamType::RealList, "Pa", "Young's modulus of each body's contact surface (one value, or one per body in `bodies` order; default: each body's own material)").optional();
  s.add("material.nu", tendril::ParamType::RealList, "-", "Poisson's ratio of each body (one value, or one per body; with the bodies' own material, used where the element has none)").defaults(std::vector<double>{1.0 / 3.0});
  s.add("pairs", tendril::ParamType::StringList, "", "the pair types searched (default: all three)")
      .one_of({"filament-filament", "filament-sheet", "sheet-sheet"})
      .optional();
  // The earlier form, a map of switches (each true when left out); not together with the list.
  s.boolean("pairs.filament_filament", "search capsule–capsule pairs (between filaments and self contact)").optional();
  s.boolean("pairs.filament_sheet", "search capsule–sheet-triangle pairs").optional();
  s.boolean("pairs.sheet_sheet", "search sheet-triangle pairs (between sheets and self contact)").optional();
  s.real("friction.mu_s", "-", "static Coulomb coefficient; 0 runs no friction").at_least(0).defaults(0.0);
  s.real("friction.mu_d", "-", "dynamic Coulomb coefficient (default 0.9 mu_s)").at_least(0).optional();
  s.boolean("friction.latch_slip", "a contact that slips in an iteration of a step slides (mu_d) for the rest of it; "
                                   "false: Newton may cycle at the static limit (contact/law/README.md)").defaults(true);
  s.string("friction.tangent", "lagged (symmetric, default) or exact (non-symmetric, needs solver lu)").one_of({"lagged", "exact"}).defaults(std::string("lagged"));
  s.real("damping.restitution", "-", "Kelvin–Voigt dashpot set by a restitution coefficient in (0, 1]").greater_than(0).at_most(1).optional();
  s.real("damping.coefficient", "N s/m", "Kelvin–Voigt linear dashpot coefficient").at_least(0).optional();
  s.real("skin", "m", "candidate search skin, the smallest it adapts to (default: half the smallest radius or half thickness)").at_least(0).optional();
  s.real("skin_max", "m", "the largest skin it adapts to after fast steps (default 8 x skin; = skin: a fixed skin)").at_least(0).optional();
  s.real("self_exclusion.arclength", "m", "capsules of one filament closer than this along it never collide (default 4 r)").at_least(0).optional();
  s.real("self_exclusion.distance", "m", "triangles of one sheet closer than this in the reference configuration never "
                                         "collide (default 2 h, the largest thickness; 0: none)")
      .at_least(0)
      .optional();
  s.integer("self_exclusion.rings", "sheet triangles sharing a vertex (1) or within two rings (2) never collide").defaults(std::int64_t{1});
  s.boolean("admissibility.check", "refuse (reject and shrink) steps in which a contact penetrates too deep or a primitive passes through another").defaults(true);
  s.real("admissibility.max_penetration", "-", "largest overlap a step may reach, as a fraction of min(r, h) of the pair").greater_than(0).less_than(1).defaults(0.5);
  s.real("admissibility.max_deepening", "-", "how far a step may deepen a contact beyond max_penetration, as a fraction of min(r, h) (0: never beyond it)").at_least(0).defaults(0.05);
  s.real("deep_barrier.start", "-", "overlap, as a fraction of min(r, h) of the pair, beyond which a barrier stiffens Hertz's law and keeps centre lines off middle surfaces").greater_than(0).less_than(1).defaults(0.5);
  s.real("deep_barrier.strength", "-", "the barrier's force half way from its start to the middle surface, as a multiple of Hertz's force there (0: Hertz alone)").at_least(0).defaults(1.0);
  s.boolean("admissibility.tunnelling", "also refuse steps in which a pair comes that deep in between (swept test: no passing through)").defaults(true);
  r.add_interaction("hertz_coulomb",
                    "Hertz–Kelvin–Voigt normal force and Coulomb stick–slip friction between filaments and sheets", s,
                    [](const tendril::InteractionArgs& a) { return std::make_unique<tendril::hertz_coulomb::HertzCoulomb>(a); });
  tendril::hertz_coulomb::register_conformance_samples(r);
}

}  // namespace

TENDRIL_PLUGIN("hertz_coulomb", register_types)
