#include <string>

#include <tendril/plugin.hpp>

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
  // Two beams crossing at an angle, overlapping by a fifth of a radius: capsule–capsule.
  r.add_sample("hertz_coulomb", {"crossed_beams", R"(
bodies:
  - name: a
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0.05, 0]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
  - name: b
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0.05, -0.5, 0.09], [-0.05, 0.5, 0.09]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}}
)", 5e-3});
  // A beam lying on a flat sheet (subdivision limit surface), one end pressed in: capsule–sheet.
  r.add_sample("hertz_coulomb", {"beam_on_sheet", R"(
bodies:
  - name: sheet
    element: loop_shell
    mesh: {generator: rectangle, size: [1.0, 1.0], elements: [4, 4], ghost_layers: 1, origin: [-0.5, -0.5, 0]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
  - name: beam
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.1, -0.05, 0.05], [0.15, 0.1, 0.1]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e6, 1.0e7], nu: [0.3]}}
)", 5e-3});
  // Deep contact, on the deep barrier (deep_barrier.hpp): crossed beams overlapping by 1.2 r
  // (barrier from 0.5 r), and a beam whose lower end is 0.02 from the sheet's middle surface
  // (overlap 2 h; barrier from h/2).
  r.add_sample("hertz_coulomb", {"crossed_beams_deep", R"(
bodies:
  - name: a
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0.05, 0]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
  - name: b
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0.05, -0.5, 0.04], [-0.05, 0.5, 0.04]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}, admissibility: {check: false}}
)", 5e-3});
  r.add_sample("hertz_coulomb", {"beam_deep_in_sheet", R"(
bodies:
  - name: sheet
    element: loop_shell
    mesh: {generator: rectangle, size: [1.0, 1.0], elements: [4, 4], ghost_layers: 1, origin: [-0.5, -0.5, 0]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
  - name: beam
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.1, -0.05, 0.02], [0.15, 0.1, 0.07]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e6, 1.0e7], nu: [0.3]}, admissibility: {check: false}}
)", 5e-3});
  // Two flat sheets a little closer than their thickness: sheet–sheet between bodies.
  r.add_sample("hertz_coulomb", {"stacked_sheets", R"(
bodies:
  - name: lower
    element: loop_shell
    mesh: {generator: rectangle, size: [1.0, 1.0], elements: [3, 3], ghost_layers: 1, origin: [-0.5, -0.5, 0]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
  - name: upper
    element: loop_shell
    mesh: {generator: rectangle, size: [0.8, 0.7], elements: [3, 3], ghost_layers: 1, origin: [-0.3, -0.4, 0.017]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e6]}}
)", 2e-3});
  // A fold's crest on a sheet: a cylinder patch (R = 0.5, 10 degrees per row) whose crest row,
  // a line of vertices and edges, presses 3 mm into a flat sheet above it. There the closest
  // features of the two triangles' meshes (a crest vertex over a face, a crest edge across an
  // edge) switch, where the single-point law kinked; the samples (sheet_pair.hpp) do not. The
  // crest's limit points lie R (1 - cos 10 deg) / 3 = 2.53 mm below the nodes: z = 0.497468.
  // Without and with stick friction at the samples' load centre.
  const std::string crest = R"(
bodies:
  - name: fold
    element: loop_shell
    mesh: {generator: cylinder_patch, radius: 0.5, length: 0.6, opening: 40, elements: [3, 4], ghost_layers: 1}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
  - name: flat
    element: loop_shell
    mesh: {generator: rectangle, size: [0.4, 0.3], elements: [3, 3], ghost_layers: 1, origin: [0.1, -0.15, 0.514468]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
interactions:
)";
  r.add_sample("hertz_coulomb", {"sheet_crest_on_sheet", crest + "  - {type: hertz_coulomb, material: {E: [1.0e6]}}\n", 1e-3});
  r.add_sample("hertz_coulomb", {"sheet_crest_on_sheet_friction",
                                 crest + "  - {type: hertz_coulomb, material: {E: [1.0e6]}, friction: {mu_s: 0.5}}\n", 1e-3,
                                 false});
  // The stacked sheets with stick friction.
  r.add_sample("hertz_coulomb", {"stacked_sheets_friction", R"(
bodies:
  - name: lower
    element: loop_shell
    mesh: {generator: rectangle, size: [1.0, 1.0], elements: [3, 3], ghost_layers: 1, origin: [-0.5, -0.5, 0]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
  - name: upper
    element: loop_shell
    mesh: {generator: rectangle, size: [0.8, 0.7], elements: [3, 3], ghost_layers: 1, origin: [-0.3, -0.4, 0.017]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e6]}, friction: {mu_s: 0.5}}
)", 2e-3, false});
  // The crossed beams with stick friction (its anchors are fixed in space: no rigid-motion check).
  r.add_sample("hertz_coulomb", {"crossed_beams_friction", R"(
bodies:
  - name: a
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0.05, 0]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
  - name: b
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0.05, -0.5, 0.09], [-0.05, 0.5, 0.09]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}, friction: {mu_s: 0.5}}
)", 5e-3, false});
  // Two beams side by side, 6.3 degrees apart: inside the blend of the point and line laws
  // (capsule_pair.hpp), its torque included; several of the line law's samples touch. Without
  // and with stick friction at the blended laws' load centre.
  const std::string side_by_side = R"(
bodies:
  - name: a
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, -0.05, 0], [0.5, 0.05, 0]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
  - name: b
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0.005, 0.09], [0.5, -0.005, 0.09]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
)";
  r.add_sample("hertz_coulomb", {"side_by_side_beams",
                                 side_by_side + "  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}}\n", 5e-3});
  r.add_sample("hertz_coulomb",
               {"side_by_side_beams_friction",
                side_by_side + "  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}, friction: {mu_s: 0.5}}\n", 5e-3,
                false});
  // The crossed beams with the exact (non-symmetric) friction tangent.
  r.add_sample("hertz_coulomb", {"crossed_beams_exact_friction", R"(
bodies:
  - name: a
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0.05, 0]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
  - name: b
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0.05, -0.5, 0.09], [-0.05, 0.5, 0.09]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}, friction: {mu_s: 0.5, tangent: exact}}
solver: {type: lu}
)", 5e-3, false});
}

}  // namespace

TENDRIL_PLUGIN("hertz_coulomb", register_types)
