#pragma once
// Scenes shared by the newmark and explicit tests, so both schemes are checked on the very
// same problems. `settings` is appended inside the integrator map ("dt: 0.1, t_end: 5").
#include <string>

namespace tendril::testing {

// Two truss bars, both ends held, the middle node free along x: k = m = omega = 1.
inline std::string two_bar_oscillator(const std::string& integrator, const std::string& settings) {
  return R"(
bodies:
  - name: pair
    element: truss
    mesh: {generator: explicit, nodes: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], cells: [[0, 1], [1, 2]]}
    material: {E: 0.5, density: 1.0}
    section: {A: 1.0}
    boundary:
      - {nodes: [0, 2], fix: all}
      - {nodes: [1], fix: [uy, uz]}
integrator: {type: )" + integrator + ", initial: {velocity: [1.0e-5, 0, 0]}, " + settings + "}\n";
}

// A stiff bar (length 1e-4) joined to a soft one (length 1): stiffness ratio 1e4.
inline std::string stiff_soft_chain(const std::string& integrator, const std::string& settings) {
  return R"(
bodies:
  - name: chain
    element: truss
    mesh: {generator: explicit, nodes: [[0, 0, 0], [1.0e-4, 0, 0], [1.0001, 0, 0]], cells: [[0, 1], [1, 2]]}
    material: {E: 1.0, density: 1.0}
    section: {A: 1.0}
    boundary:
      - {nodes: [0], fix: all}
      - {nodes: [1, 2], fix: [uy, uz]}
integrator: {type: )" + integrator + ", initial: {velocity: [1.0e-7, 0, 0]}, " + settings + "}\n";
}

}  // namespace tendril::testing
