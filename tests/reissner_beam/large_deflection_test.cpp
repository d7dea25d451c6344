// Large deflections of a cantilever against closed-form solutions:
//  - roll-up by an end moment M (pure bending): the centreline is a circular arc of radius
//    EI / M; at M = 2 pi EI / L a full circle. The co-rotational nodes lie on a circle of
//    radius (L/n) / (2 sin(M L / (2 n EI))), so the tip error falls as n^-2 and vanishes at the
//    full circle itself (a regular polygon closes); both are checked, the rate is measured.
//  - tip dead load P (Mattiasson 1981): the elastica solution by elliptic integrals,
//    computed here with std::comp_ellint_1/ellint_1/comp_ellint_2/ellint_2.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "beam_fixture.hpp"

namespace tendril::beam::testing {
namespace {

constexpr double kPi = std::numbers::pi;

// Slender general section, EI = 1, L = 1: axial and shear flexibility ~1e-7 of bending, so
// the inextensible elastica is the reference.
BeamProperties slender() {
  BeamProperties p;
  p.stiffness = {.EA = 1e7, .GJ = 0.8, .EI1 = 1.0, .EI2 = 1.0, .kGA = 1e7};
  return p;
}

struct RollUp {
  double error_half = 0;   // tip position error at M = pi EI / L (half circle)
  double error_full = 0;   // at M = 2 pi EI / L (full circle)
  Mat3 tip_triad_full;
  std::vector<double> curvature;
  std::vector<double> bending_density;
};

RollUp roll_up(int n) {
  BeamFixture f(straight_mesh(Vec3::Zero(), Vec3::UnitX(), n), slender());
  f.fix_all(0);
  // The planar problem: a spatially fixed end moment is conservative only in the plane (out of
  // it the symmetric tangent turns indefinite and Newton would amplify round-off there).
  for (int i = 1; i <= n; ++i) f.fix(i, {2, 3, 4});
  f.load(n, 5, 2 * kPi);  // moment about z, times the pseudo-time t in [0, 1]
  f.finalize();
  RollUp out;
  const int steps = 16;
  for (int k = 1; k <= steps; ++k) {
    const double t = double(k) / steps;
    f.solve(t, 1e-7);  // |r| floor: round-off of EA / Le ~ 1e-8
    const double R = 1.0 / (2 * kPi * t);  // EI / M
    const double phi = 1.0 / R;            // L / R
    const Vec3 exact(R * std::sin(phi), R * (1 - std::cos(phi)), 0.0);
    const double err = (f.position(n) - exact).norm();
    if (2 * k == steps) out.error_half = err;
    if (k == steps) out.error_full = err;
  }
  // Tip triad relative to its reference: the identity after a full turn.
  out.tip_triad_full = f.triad(n) * quat_to_matrix(f.model.reference_orientations().data() + 4 * n).transpose();
  const OutputGeometry g = f.beam->output(f.model.view());
  for (const auto& field : g.cell_fields) {
    if (field.name == "curvature") out.curvature = field.values;
    if (field.name == "bending_energy_density") out.bending_density = field.values;
  }
  return out;
}

TEST(RollUp, ConvergesQuadraticallyAndClosesTheCircle) {
  std::vector<double> errors;
  for (int n : {4, 8, 16, 32}) {
    const RollUp r = roll_up(n);
    errors.push_back(r.error_half);
    std::printf("roll-up, %2d elements: tip error at the half circle %.3e, at the full circle %.1e\n", n,
                r.error_half, r.error_full);
    // The full circle: tip back at the clamp, tip triad back to the reference (rotated 2 pi).
    EXPECT_LT(r.error_full, 1e-6) << n << " elements";
    EXPECT_LT((r.tip_triad_full - Mat3::Identity()).norm(), 1e-6) << n << " elements";
    // Pure bending: curvature M / EI = 2 pi and bending energy density M^2 / (2 EI) everywhere.
    ASSERT_EQ(int(r.curvature.size()), n);
    for (int e = 0; e < n; ++e) {
      EXPECT_NEAR(r.curvature[e], 2 * kPi, 1e-7);
      EXPECT_NEAR(r.bending_density[e], 2 * kPi * kPi, 1e-6);
    }
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double rate = std::log2(errors[i] / errors[i + 1]);
    EXPECT_NEAR(rate, 2.0, 0.05) << "between " << (4 << i) << " and " << (8 << i) << " elements";
  }
  // The leading term of the polygon's radius error: 2 (R' - R) ~ 2 R x^2 / 6, x = pi / (2 n).
  const double R = 1 / kPi, x = kPi / (2 * 32);
  EXPECT_NEAR(errors.back(), R * x * x / 3, 0.01 * R * x * x / 3);
}

// Mattiasson's elastica for a cantilever (length L, clamped horizontally) under a vertical
// tip dead load P, alpha = P L^2 / EI. With k^2 = (1 + sin theta0) / 2 and
// phi1 = asin(1 / (k sqrt 2)):  sqrt(alpha) = K(k) - F(phi1, k);
//   tip deflection  v / L = 1 - 2 (E(k) - E(phi1, k)) / sqrt(alpha),
//   tip abscissa    x / L = sqrt(2 sin theta0 / alpha).
struct Elastica {
  double theta0, v, x;
};

Elastica mattiasson(double alpha) {
  auto residual = [&](double theta0) {
    const double k = std::sqrt((1 + std::sin(theta0)) / 2);
    const double phi1 = std::asin(1 / (k * std::sqrt(2.0)));
    return std::comp_ellint_1(k) - std::ellint_1(k, phi1) - std::sqrt(alpha);
  };
  double lo = 1e-12, hi = kPi / 2 - 1e-12;  // the residual increases with theta0
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) < 0 ? lo : hi) = mid;
  }
  const double theta0 = 0.5 * (lo + hi);
  const double k = std::sqrt((1 + std::sin(theta0)) / 2);
  const double phi1 = std::asin(1 / (k * std::sqrt(2.0)));
  const double v = 1 - 2 * (std::comp_ellint_2(k) - std::ellint_2(k, phi1)) / std::sqrt(alpha);
  return {theta0, v, std::sqrt(2 * std::sin(theta0) / alpha)};
}

TEST(Mattiasson, EllipticSolutionMatchesThePublishedTable) {
  // Mattiasson (1981), Table 1, PL^2/EI = 1 and 10: -v/L, 1 - x/L, tip angle.
  const Elastica a = mattiasson(1.0);
  EXPECT_NEAR(a.v, 0.30172, 1e-5);
  EXPECT_NEAR(1 - a.x, 0.05643, 1e-5);
  EXPECT_NEAR(a.theta0, 0.46135, 1e-5);
  const Elastica b = mattiasson(10.0);
  EXPECT_NEAR(b.v, 0.81061, 1e-5);
  EXPECT_NEAR(1 - b.x, 0.55500, 1e-5);
  EXPECT_NEAR(b.theta0, 1.43029, 1e-5);
}

// Runs the load path alpha = 1..10; the largest tip position and tip angle errors over it.
struct PathError {
  double position = 0, angle = 0;
};

PathError mattiasson_error(int n) {
  BeamFixture f(straight_mesh(Vec3::Zero(), Vec3::UnitX(), n), slender());
  f.fix_all(0);
  f.load(n, 1, -1.0);  // P = t (EI = L = 1, so alpha = t), downwards
  f.finalize();
  PathError worst;
  for (int alpha = 1; alpha <= 10; ++alpha) {
    f.solve(alpha, 1e-6);  // |r| floor: round-off of EA / Le ~ 1e-8
    const Elastica e = mattiasson(alpha);
    const Vec3 tip = f.position(n);
    worst.position = std::max(worst.position, std::hypot(tip.x() - e.x, tip.y() + e.v));
    // The tip angle: the triad's first director is the tangent, rotated by -theta0 about z.
    const Vec3 d1 = f.triad(n).col(0);
    worst.angle = std::max(worst.angle, std::fabs(std::atan2(-d1.y(), d1.x()) - e.theta0));
  }
  return worst;
}

TEST(Mattiasson, TipDeflectionConverges) {
  const PathError e8 = mattiasson_error(8), e16 = mattiasson_error(16);
  std::printf("Mattiasson path alpha = 1..10, worst errors: 8 elements %.3e (angle %.3e), 16 elements %.3e (angle %.3e)\n",
              e8.position, e8.angle, e16.position, e16.angle);
  EXPECT_LT(e16.position, 2e-3);
  EXPECT_LT(e16.angle, 2e-3);
  for (double rate : {std::log2(e8.position / e16.position), std::log2(e8.angle / e16.angle)}) {
    EXPECT_GT(rate, 1.8);
    EXPECT_LT(rate, 2.2);
  }
}

}  // namespace
}  // namespace tendril::beam::testing

namespace tendril::beam::testing {
namespace {

TEST(Newton, ConvergesQuadraticallyWithTheConsistentTangent) {
  // A spatial cantilever under a tip dead load (0, -1, 0.3) t, t = 1..10 (large 3D deflection
  // with torsion). Moderately stiff axial and shear (EA = kGA = 1e3 EI / L^2) so that the
  // quadratic range is wide enough to see. From the first residual below 1e-3 (forces ~1),
  // Newton with a consistent tangent reaches 1e-10 in at most 3 more iterations (1e-3, 1e-6,
  // 1e-12); a linearly convergent iteration would need 7 at rate 0.1 and 4 even at rate 0.01.
  BeamProperties p;
  p.stiffness = {.EA = 1e3, .GJ = 0.8, .EI1 = 1.0, .EI2 = 1.0, .kGA = 1e3};
  const int n = 16;
  BeamFixture f(straight_mesh(Vec3::Zero(), Vec3::UnitX(), n), p);
  f.fix_all(0);
  f.load(n, 1, -1.0);
  f.load(n, 2, 0.3);
  f.finalize();
  for (int step = 1; step <= 10; ++step) {
    f.solve(step, 1e-10);
    const std::vector<double>& r = f.residual_history;
    std::size_t first = 0;
    while (first < r.size() && r[first] >= 1e-3) ++first;
    ASSERT_LT(first, r.size());
    EXPECT_LE(r.size() - 1 - first, 3u) << "step " << step;
    EXPECT_LE(f.residual_history.size(), 9u) << "step " << step;
  }
}

}  // namespace
}  // namespace tendril::beam::testing
