#pragma once
// The von Mises truss of the static tests: two bars from (-1, 0) and (1, 0) to the apex
// (0, 0.1), EA = 2e7 N, apex held in the plane (uz) and loaded downward by 1e4 N times
// `scale` (a load entry's tail, e.g. ", scale: {type: linear, slope: 1}", or "").
#include <string>

namespace tendril::testing {

inline std::string von_mises_truss(const std::string& integrator,
                                   const std::string& scale = ", scale: {type: linear, slope: 1}") {
  return R"(
bodies:
  - name: truss
    element: truss
    mesh: {generator: explicit, nodes: [[-1, 0, 0], [0, 0.1, 0], [1, 0, 0]], cells: [[0, 1], [1, 2]]}
    material: {E: 2.0e11}
    section: {A: 1.0e-4}
    boundary:
      - {nodes: [0, 2], fix: all}
      - {nodes: [1], fix: [uz]}
    loads:
      - {nodes: [1], force: [0, -1.0e4, 0])" + scale + R"(}
integrator: )" + integrator + "\n";
}

}  // namespace tendril::testing
