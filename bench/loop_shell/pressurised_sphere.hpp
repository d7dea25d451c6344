#pragma once
// The pressurised icosphere shell of the speed benchmarks (R = 1, E = 1e7, nu = 0.3,
// h = 0.01, internal pressure 1), supported against rigid motion only.
#include <string>

namespace shell_bench {

inline std::string pressurised_sphere(int level) {
  return R"(
bodies:
  - name: sphere
    element: loop_shell
    mesh: {generator: icosphere, radius: 1.0, level: )" + std::to_string(level) + R"(}
    material: {E: 1.0e7, nu: 0.3}
    thickness: 0.01
    pressure: 1.0
    boundary:
      - {near: [0, 0, 1], fix: [ux, uy]}
      - {near: [0, 0, -1], fix: [ux, uy]}
      - {plane: {axis: y, at: 0, tol: 1e-9}, fix: [uy]}
      - {near: [0.9510565163, 0.3090169944, 0], fix: [uz]}
)";
}

}  // namespace shell_bench
