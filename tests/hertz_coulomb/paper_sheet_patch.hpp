#pragma once
// A 20 mm square patch of the paper's sheet (h = 0.5 mm, E_s = 1e5 Pa, nu = 1/3, 1 g/cm^3) in
// z = 0, 8 x 8 Loop elements, its edges fixed: the scene body the filament-on-sheet tests share.
#include <string>

namespace hc_test {

inline std::string paper_sheet_patch_yaml() {
  return R"(
  - name: sheet
    element: loop_shell
    mesh: {generator: rectangle, size: [0.02, 0.02], elements: [8, 8], origin: [-0.01, -0.01, 0]}
    material: {E: 1.0e5, nu: 0.3333333333, density: 1000}
    thickness: 0.0005
    boundary:
      - {plane: {axis: x, at: -0.01}, fix: all}
      - {plane: {axis: x, at: 0.01}, fix: all}
      - {plane: {axis: y, at: -0.01}, fix: all}
      - {plane: {axis: y, at: 0.01}, fix: all}
)";
}

}  // namespace hc_test
