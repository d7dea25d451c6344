#pragma once
// Square plates of the Loop shell with an explicit ghost row (`ghost_layers: 1`, `edges:
// none`) whose boundaries are written as kernel mirror ties: simply supported edges (a
// half-turn about the edge line: w and the normal in-plane displacement odd, the tangential
// one even — the odd extension of Navier's series), symmetry planes, and exact clamps (edge
// row held, ghost row the even image of the first interior row). Uniform load q downwards;
// deflections in units of q L^4 / D. Shared by tests/loop_shell/test_ties.cpp and the study
// bench/loop_shell_ties.
#include <string>
#include <vector>

#include "shell_fixture.hpp"

namespace tie_plates {

using shell_test::ShellModel;

constexpr double kE = 1.0e6, kNu = 0.3, kH = 0.01, kQ = 1e-5;
inline const double kD = kE * kH * kH * kH / (12 * (1 - kNu * kNu));

inline std::string f(double v) { return tendril::format_double(v); }

// A flat plate [0, lx] x [0, ly] with one explicit ghost row under the uniform load q
// (downwards); the lattice's diagonals are mirrored across the lines i = k for k in `mi` and
// j = k for k in `mj` (empty: the uniform lattice).
inline std::string lines(const std::vector<int>& k) {
  std::string s = "[";
  for (std::size_t a = 0; a < k.size(); ++a) s += (a ? ", " : "") + std::to_string(k[a]);
  return s + "]";
}
inline std::string plate_body(double lx, double ly, int nx, int ny, const std::vector<int>& mi, const std::vector<int>& mj) {
  return "bodies:\n  - name: plate\n    element: loop_shell\n    edges: none\n"
         "    mesh: {generator: rectangle, size: [" + f(lx) + ", " + f(ly) + "], elements: [" + std::to_string(nx) + ", " +
         std::to_string(ny) + "], ghost_layers: 1, mirror: {i: " + lines(mi) + ", j: " + lines(mj) + "}}\n"
         "    material: {E: " + f(kE) + ", nu: " + f(kNu) + "}\n    thickness: " + f(kH) + "\n"
         "    body_force: [0, 0, " + f(-kQ) + "]\n";
}

inline std::string mirror_tie(const char* axis, double at, const char* side, const std::string& how) {
  return std::string("  - {body: plate, mirror: {axis: ") + axis + ", at: " + f(at) + "}, side: " + side + ", " + how + "}\n";
}

// Simply supported edge on the plane axis = at: a half-turn about the edge line.
inline std::string simply_supported(const char* axis, double at, const char* side) {
  return mirror_tie(axis, at, side, std::string("signs: ") + (axis[0] == 'x' ? "[-1, 1, -1]" : "[1, -1, -1]"));
}

inline std::string symmetry_plane(const char* axis, double at) { return mirror_tie(axis, at, "above", "mode: symmetric"); }

// Clamped edge: the edge row held, the ghost row the even mirror image of the first interior row.
inline std::string clamp_hold(const char* axis, double at, double dx) {
  return std::string("      - {plane: {axis: ") + axis + ", at: " + f(at) + ", tol: " + f(1e-6 * dx) + "}, fix: all}\n";
}
inline std::string clamp_tie(const char* axis, double at, const char* side) { return mirror_tie(axis, at, side, "mode: even"); }

// Centre deflection (limit surface, positive down) in units of q L^4 / D.
inline double deflection(ShellModel& m, double x, double y, double L) {
  m.newton(1.0, 1e-12, 1e-3);
  const double p[3] = {x, y, 0};
  return -m.limit_points()[m.model.nearest_node(p)][2] * kD / (kQ * L * L * L * L);
}

// Which lattice lines are mirror lines: none (uniform lattice), the plate's edges, its centre
// lines (what a quarter model needs), or both.
enum class Mirror { none, edges, centre, edges_and_centre };

inline std::vector<int> mirror_lines(Mirror m, int n) {
  switch (m) {
    case Mirror::none: return {};
    case Mirror::edges: return {0, n};
    case Mirror::centre: return {n / 2};
    case Mirror::edges_and_centre: return {0, n / 2, n};
  }
  return {};
}

// Full plate L x L, n x n cells.
inline double full_plate(bool clamp, int n, Mirror mirror, int* equations = nullptr) {
  const double L = 1.0, dx = L / n;
  const auto k = mirror_lines(mirror, n);
  std::string s = plate_body(L, L, n, n, k, k);
  if (clamp)
    s += "    boundary:\n" + clamp_hold("x", 0, dx) + clamp_hold("x", L, dx) + clamp_hold("y", 0, dx) + clamp_hold("y", L, dx) +
         "ties:\n" + clamp_tie("x", 0, "below") + clamp_tie("x", L, "above") + clamp_tie("y", 0, "below") + clamp_tie("y", L, "above");
  else
    s += "ties:\n" + simply_supported("x", 0, "below") + simply_supported("x", L, "above") + simply_supported("y", 0, "below") +
         simply_supported("y", L, "above");
  ShellModel m(s);
  if (equations) *equations = m.model.num_equations();
  return deflection(m, L / 2, L / 2, L);
}

// Its quarter [0, L/2]^2 (n/2 cells per side) with symmetry planes at x = y = L/2: the same
// discrete problem as full_plate(clamp, n, Mirror::centre), or edges_and_centre when the
// quarter's supported edges are mirror lines too (`mirror_edges`).
inline double quarter_plate(bool clamp, int n, bool mirror_edges, int* equations = nullptr) {
  const double L = 1.0, a = L / 2, dx = L / n;
  const std::vector<int> k = mirror_edges ? std::vector<int>{0, n / 2} : std::vector<int>{n / 2};
  std::string s = plate_body(a, a, n / 2, n / 2, k, k);
  if (clamp)
    s += "    boundary:\n" + clamp_hold("x", 0, dx) + clamp_hold("y", 0, dx) + "ties:\n" + clamp_tie("x", 0, "below") +
         clamp_tie("y", 0, "below");
  else
    s += "ties:\n" + simply_supported("x", 0, "below") + simply_supported("y", 0, "below");
  s += symmetry_plane("x", a) + symmetry_plane("y", a);
  ShellModel m(s);
  if (equations) *equations = m.model.num_equations();
  return deflection(m, a, a, L);
}

}  // namespace tie_plates
