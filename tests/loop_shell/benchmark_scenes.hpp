#pragma once
// Scenes of the linear shell benchmarks, shared by tests/loop_shell and bench/loop_shell.
#include <string>

#include <tendril/output.hpp>

namespace shell_test {

// Scordelis-Lo roof (MacNeal & Harder 1985): cylinder R = 25 around x, L = 50, opening 80
// degrees, h = 0.25, E = 4.32e8, nu = 0, self-weight 90 per area, rigid diaphragms at x = 0
// and x = L, straight edges free. n x n lattice cells. Two boundary treatments:
//  - extrapolated ghosts (the shell's default `edges: ghosts`): the diaphragms hold uy, uz on
//    the end rows; first order in the mesh size;
//  - explicit ghost rows (`ghost_layers: 1`, `edges: none`): the diaphragms are kernel mirror
//    ties across x = 0 and x = L with signs [1, -1, -1] (uy, uz odd: they vanish on the
//    diaphragm; ux even: no axial stress there), the free edges' ghost rows are free DOFs.
inline std::string scordelis_lo_scene(int n, int quadrature = 3, bool tied_diaphragms = false) {
  auto f = [](double v) { return tendril::format_double(v); };
  const double L = 50;
  std::string s = "bodies:\n  - name: roof\n    element: loop_shell\n"
                  "    mesh: {generator: cylinder_patch, radius: 25, length: 50, opening: 80, elements: [" +
                  std::to_string(n) + ", " + std::to_string(n) + "]" + (tied_diaphragms ? ", ghost_layers: 1" : "") +
                  "}\n" + (tied_diaphragms ? "    edges: none\n" : "") +
                  "    material: {E: 4.32e8, nu: 0.0}\n    thickness: 0.25\n    quadrature: " +
                  std::to_string(quadrature) + "\n    body_force: [0, 0, -90]\n    boundary:\n";
  if (!tied_diaphragms)
    for (double at : {0.0, L})
      s += "      - {plane: {axis: x, at: " + f(at) + ", tol: " + f(0.01 * L / n) + "}, fix: [uy, uz]}\n";
  s += "      - {near: [25, 0, 25], fix: [ux]}\n";
  if (tied_diaphragms)
    s += "ties:\n"
         "  - {body: roof, mirror: {axis: x, at: 0}, side: below, signs: [1, -1, -1]}\n"
         "  - {body: roof, mirror: {axis: x, at: 50}, side: above, signs: [1, -1, -1]}\n";
  return s;
}
// Kirchhoff-Love (no transverse shear) converged value of the vertical deflection at the
// middle of a free edge (Kiendl 2011, PhD thesis TU Munich, Sec. 6.2.1); MacNeal & Harder's
// 0.3024 comes from a shear-deformable deep-shell solution.
constexpr double kScordelisLoKirchhoffLove = 0.3006;
constexpr double kScordelisLoMacNealHarder = 0.3024;

// Pinched cylinder with rigid end diaphragms (Belytschko et al. 1985; MacNeal & Harder):
// R = 300, L = 600, h = 3, E = 3e6, nu = 0.3, two opposite radial point loads P = 1 at
// mid-length (they act at the limit points of the loaded nodes). Full closed cylinder,
// n_axial x 2 n_axial cells; diaphragms hold uy, uz on the end rows.
inline std::string pinched_cylinder_scene(int n, int quadrature = 3) {
  auto f = [](double v) { return tendril::format_double(v); };
  const double L = 600;
  std::string s = "bodies:\n  - name: cyl\n    element: loop_shell\n"
                  "    mesh: {generator: cylinder_patch, radius: 300, length: 600, opening: 360, elements: [" +
                  std::to_string(n) + ", " + std::to_string(2 * n) + "]}\n"
                  "    material: {E: 3.0e6, nu: 0.3}\n    thickness: 3.0\n    quadrature: " + std::to_string(quadrature) +
                  "\n    boundary:\n";
  for (double at : {0.0, L})
    s += "      - {plane: {axis: x, at: " + f(at) + ", tol: " + f(0.01 * L / n) + "}, fix: [uy, uz]}\n";
  s += "      - {near: [300, 300, 0], fix: [ux]}\n";
  s += "    loads:\n      - {near: [300, 0, 300], force: [0, 0, -1]}\n      - {near: [300, 0, -300], force: [0, 0, 1]}\n";
  return s;
}
// Radial displacement under the load (Flügge's series solution, as quoted by Belytschko et
// al. 1985).
constexpr double kPinchedCylinder = 1.8248e-5;

}  // namespace shell_test
