// The plugin's conformance samples (tests/conformance runs every plugin's): one scene per
// law and regime the suite checks (force = -dE/dx, tangent = dforce/dx, rigid-motion invariance).
#include "conformance_samples.hpp"

#include <string>

namespace tendril::hertz_coulomb {

namespace {

// Beam b crosses beam a (fixed directions, 0.05 apart in x at the ends) at height z; `options`
// is appended to the interaction's map.
std::string crossed_beams(const std::string& z, const std::string& options) {
  return R"(
bodies:
  - name: a
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0.05, 0]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
  - name: b
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0.05, -0.5, )" + z + "], [-0.05, 0.5, " + z + R"(]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]})" + options + "}\n";
}

// A beam over a flat sheet (thickness 0.02) with its ends at heights z0 and z1.
std::string beam_on_sheet(const std::string& z0, const std::string& z1, const std::string& options) {
  return R"(
bodies:
  - name: sheet
    element: loop_shell
    mesh: {generator: rectangle, size: [1.0, 1.0], elements: [4, 4], ghost_layers: 1, origin: [-0.5, -0.5, 0]}
    material: {E: 1.0e6, nu: 0.3}
    thickness: 0.02
    edges: none
  - name: beam
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.1, -0.05, )" + z0 + "], [0.15, 0.1, " + z1 + R"(]], cells: [[0, 1]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e6, 1.0e7], nu: [0.3]})" + options + "}\n";
}

}  // namespace

void register_conformance_samples(Registry& r) {
  // Two beams crossing at an angle, overlapping by a fifth of a radius: capsule–capsule.
  r.add_sample("hertz_coulomb", {"crossed_beams", crossed_beams("0.09", ""), 5e-3});
  // A beam lying on a flat sheet (subdivision limit surface), one end pressed in: capsule–sheet.
  r.add_sample("hertz_coulomb", {"beam_on_sheet", beam_on_sheet("0.05", "0.1", ""), 5e-3});
  // Deep contact, on the deep barrier (deep_barrier.hpp): crossed beams overlapping by 1.2 r
  // (barrier from 0.5 r), and a beam whose lower end is 0.02 from the sheet's middle surface
  // (overlap 2 h; barrier from h/2).
  r.add_sample("hertz_coulomb", {"crossed_beams_deep", crossed_beams("0.04", ", admissibility: {check: false}"), 5e-3});
  r.add_sample("hertz_coulomb", {"beam_deep_in_sheet", beam_on_sheet("0.02", "0.07", ", admissibility: {check: false}"), 5e-3});
  // Two flat sheets a little closer than their thickness: sheet–sheet between bodies.
  const std::string stacked = R"(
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
)";
  r.add_sample("hertz_coulomb", {"stacked_sheets", stacked + "  - {type: hertz_coulomb, material: {E: [1.0e6]}}\n", 2e-3});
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
  // The crest's middle surface 1 mm (h / 20) under the flat sheet's: within the crossing guard's
  // reach (h / 10, crossing_guard.hpp): some ten vertex–face and edge–edge terms act. (None is
  // faded out for parallel edges here; the unit tests cover those.)
  std::string crest_at_guard = crest;
  crest_at_guard.replace(crest_at_guard.find("0.514468]"), 9, "0.498468]");
  r.add_sample("hertz_coulomb", {"sheet_crest_at_crossing_guard",
                                 crest_at_guard + "  - {type: hertz_coulomb, material: {E: [1.0e6]}, admissibility: {check: false}}\n",
                                 1e-3});
  r.add_sample("hertz_coulomb", {"sheet_crest_on_sheet_friction",
                                 crest + "  - {type: hertz_coulomb, material: {E: [1.0e6]}, friction: {mu_s: 0.5}}\n", 1e-3,
                                 false});
  // The stacked sheets with stick friction.
  r.add_sample("hertz_coulomb", {"stacked_sheets_friction",
                                 stacked + "  - {type: hertz_coulomb, material: {E: [1.0e6]}, friction: {mu_s: 0.5}}\n", 2e-3,
                                 false});
  // The crossed beams with stick friction (its anchors are fixed in space: no rigid-motion check).
  r.add_sample("hertz_coulomb", {"crossed_beams_friction", crossed_beams("0.09", ", friction: {mu_s: 0.5}"), 5e-3, false});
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
  r.add_sample("hertz_coulomb", {"crossed_beams_exact_friction", crossed_beams("0.09", ", friction: {mu_s: 0.5, tangent: exact}") + "solver: {type: lu}\n", 5e-3, false});
}

}  // namespace tendril::hertz_coulomb
