#include "loop_basis.hpp"

namespace tendril::loop_shell {
namespace {

// One monomial c * u^a v^b w^c of a basis function (coefficients times 12).
struct Monomial { int coef, pu, pv, pw; };
struct Poly { int count; Monomial m[15]; };

// Stam 1998 / Cirak et al. 2000 (Appendix), control points in the numbering of
// loop_basis.hpp. Each row is 12 * N_i; the rows sum to 12 (u+v+w)^4.
const Poly kPolys[12] = {
    {2, {{1, 4, 0, 0}, {2, 3, 1, 0}}},
    {2, {{1, 4, 0, 0}, {2, 3, 0, 1}}},
    {9, {{1, 4, 0, 0}, {2, 3, 0, 1}, {6, 3, 1, 0}, {6, 2, 1, 1}, {12, 2, 2, 0}, {6, 1, 2, 1},
         {6, 1, 3, 0}, {2, 0, 3, 1}, {1, 0, 4, 0}}},
    {15, {{6, 4, 0, 0}, {24, 3, 0, 1}, {24, 2, 0, 2}, {8, 1, 0, 3}, {1, 0, 0, 4}, {24, 3, 1, 0},
          {60, 2, 1, 1}, {36, 1, 1, 2}, {6, 0, 1, 3}, {24, 2, 2, 0}, {36, 1, 2, 1},
          {12, 0, 2, 2}, {8, 1, 3, 0}, {6, 0, 3, 1}, {1, 0, 4, 0}}},
    {9, {{1, 4, 0, 0}, {6, 3, 0, 1}, {12, 2, 0, 2}, {6, 1, 0, 3}, {1, 0, 0, 4}, {2, 3, 1, 0},
         {6, 2, 1, 1}, {6, 1, 1, 2}, {2, 0, 1, 3}}},
    {2, {{2, 1, 3, 0}, {1, 0, 4, 0}}},
    {15, {{1, 4, 0, 0}, {6, 3, 0, 1}, {12, 2, 0, 2}, {6, 1, 0, 3}, {1, 0, 0, 4}, {8, 3, 1, 0},
          {36, 2, 1, 1}, {36, 1, 1, 2}, {8, 0, 1, 3}, {24, 2, 2, 0}, {60, 1, 2, 1},
          {24, 0, 2, 2}, {24, 1, 3, 0}, {24, 0, 3, 1}, {6, 0, 4, 0}}},
    {15, {{1, 4, 0, 0}, {8, 3, 0, 1}, {24, 2, 0, 2}, {24, 1, 0, 3}, {6, 0, 0, 4}, {6, 3, 1, 0},
          {36, 2, 1, 1}, {60, 1, 1, 2}, {24, 0, 1, 3}, {12, 2, 2, 0}, {36, 1, 2, 1},
          {24, 0, 2, 2}, {6, 1, 3, 0}, {8, 0, 3, 1}, {1, 0, 4, 0}}},
    {2, {{2, 1, 0, 3}, {1, 0, 0, 4}}},
    {2, {{2, 0, 3, 1}, {1, 0, 4, 0}}},
    {9, {{2, 1, 0, 3}, {1, 0, 0, 4}, {6, 1, 1, 2}, {6, 0, 1, 3}, {6, 1, 2, 1}, {12, 0, 2, 2},
         {2, 1, 3, 0}, {6, 0, 3, 1}, {1, 0, 4, 0}}},
    {2, {{1, 0, 0, 4}, {2, 0, 1, 3}}},
};

// x^p and its first two derivatives.
struct Pow { double f, d, dd; };
Pow power(double x, int p) {
  auto ipow = [](double b, int e) { double r = 1.0; for (int i = 0; i < e; ++i) r *= b; return r; };
  return {ipow(x, p), p >= 1 ? p * ipow(x, p - 1) : 0.0, p >= 2 ? p * (p - 1) * ipow(x, p - 2) : 0.0};
}

}  // namespace

const std::array<std::array<int, 2>, 12> kRegularLattice = {{{0, -1}, {-1, 0}, {1, -1}, {0, 0},
                                                             {-1, 1}, {2, -1}, {1, 0}, {0, 1},
                                                             {-1, 2}, {2, 0}, {1, 1}, {0, 2}}};

RegularBasis regular_basis(double v, double w) {
  const double u = 1.0 - v - w;
  RegularBasis b;
  for (int i = 0; i < 12; ++i) {
    // Partial derivatives in the homogeneous variables, then the chain rule with
    // du/dv = du/dw = -1.
    double f = 0, fu = 0, fv = 0, fw = 0, fuu = 0, fvv = 0, fww = 0, fuv = 0, fuw = 0, fvw = 0;
    for (int k = 0; k < kPolys[i].count; ++k) {
      const Monomial& m = kPolys[i].m[k];
      const Pow a = power(u, m.pu), bb = power(v, m.pv), c = power(w, m.pw);
      const double s = m.coef / 12.0;
      f += s * a.f * bb.f * c.f;
      fu += s * a.d * bb.f * c.f;
      fv += s * a.f * bb.d * c.f;
      fw += s * a.f * bb.f * c.d;
      fuu += s * a.dd * bb.f * c.f;
      fvv += s * a.f * bb.dd * c.f;
      fww += s * a.f * bb.f * c.dd;
      fuv += s * a.d * bb.d * c.f;
      fuw += s * a.d * bb.f * c.d;
      fvw += s * a.f * bb.d * c.d;
    }
    b.N[i] = f;
    b.N_1[i] = fv - fu;
    b.N_2[i] = fw - fu;
    b.N_11[i] = fvv - 2 * fuv + fuu;
    b.N_22[i] = fww - 2 * fuw + fuu;
    b.N_12[i] = fvw - fuv - fuw + fuu;
  }
  return b;
}

}  // namespace tendril::loop_shell
