// coil_inclination (the spiral's band half-width theta, docs/order-parameters.md) on curves of
// known latitudes: touching rows of tube radius r on the unit sphere, the paper's "rings over an
// equatorial band".
#include <gtest/gtest.h>

#include "shapes.hpp"

namespace order = tendril::order;
using shapes::kPi;
using shapes::Point;

namespace {

Point on_sphere(double lat, double lon) {
  return shapes::place({std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)});
}

// k rows at latitudes (2j - k + 1) rho (touching tubes of radius rho on the unit sphere), one
// full turn each, climbed by meridional steps at longitude 0; the bottom and top rows get half a
// turn more (longitudes pi..2pi and 0..pi) and the curve closes down the meridian at longitude pi,
// so the wire's centroid is the sphere's centre. With `hairpins`, the curve also runs up to
// latitude -80 degrees and back at longitude 0 and to +80 degrees at longitude pi (the polar
// caps, which are not coil; point-symmetric like the spiral's S-curves, so the centroid stays).
struct Rows {
  std::vector<Point> points;
  double theta = 0, coil_fraction = 0;
};
Rows rows(int k, double rho, bool hairpins, int n = 2000) {
  Rows out;
  const double d = 2 * kPi / n;
  auto lat = [&](int j) { return (2 * j - k + 1) * rho; };
  auto meridian = [&](double from, double to, double lon) {  // excludes `from`, includes `to`
    const int m = std::max(1, int(std::round(std::abs(to - from) / d)));
    for (int i = 1; i <= m; ++i) out.points.push_back(on_sphere(from + (to - from) * i / m, lon));
  };
  auto row = [&](double phi, double lon0, double lon1) {  // excludes lon1
    const int m = int(std::round((lon1 - lon0) / d));
    for (int i = 0; i < m; ++i) out.points.push_back(on_sphere(phi, lon0 + (lon1 - lon0) * i / m));
  };
  const double cap = 80 * kPi / 180;
  double coil = 0, moment = 0;
  auto weigh = [&](double phi, double turns) {
    coil += turns * 2 * kPi * std::cos(phi);
    moment += turns * 2 * kPi * std::cos(phi) * phi * phi;
  };
  row(lat(0), kPi, 2 * kPi);
  weigh(lat(0), 0.5);
  if (hairpins) {
    out.points.push_back(on_sphere(lat(0), 0));
    meridian(lat(0), -cap, 0);
    meridian(-cap, lat(0), 0);
    out.points.pop_back();
  }
  for (int j = 0; j < k; ++j) {
    row(lat(j), 0, 2 * kPi);
    weigh(lat(j), 1);
    if (j + 1 < k) {
      out.points.push_back(on_sphere(lat(j), 0));
      meridian(lat(j), lat(j + 1), 0);
      out.points.pop_back();
    }
  }
  row(lat(k - 1), 0, kPi);
  weigh(lat(k - 1), 0.5);
  out.points.push_back(on_sphere(lat(k - 1), kPi));
  if (hairpins) {
    meridian(lat(k - 1), cap, kPi);
    meridian(cap, lat(k - 1), kPi);
  }
  meridian(lat(k - 1), lat(0), kPi);
  out.points.pop_back();  // the start again
  out.theta = std::sqrt(3 * moment / coil + rho * rho);
  out.coil_fraction = coil / order::polyline_length(out.points, true);
  return out;
}

}  // namespace

TEST(CoilInclination, TouchingRowsGiveTheirBand) {
  // k rows of tubes of radius rho cover the band of half-width k rho; with the extra half turns
  // of the end rows the second moment moves a little (theta computed from the rows' lengths).
  const double rho = 0.05;
  for (int k : {2, 3, 4}) {
    const Rows s = rows(k, rho, false);
    const auto c = order::coil_inclination(s.points, rho);
    EXPECT_NEAR(c.theta, s.theta, 1e-3 * s.theta) << k << " rows";
    EXPECT_NEAR(c.coil_fraction, s.coil_fraction, 2e-3) << k << " rows";
    EXPECT_GT(c.theta, (k - 0.5) * rho) << k << " rows";
    EXPECT_LT(c.theta, (k + 0.5) * rho) << k << " rows";
    // The axis is the rows' (place() turned z): latitudes measured from the right pole.
    const Point z = shapes::place({0, 0, 1}), o = shapes::place({0, 0, 0});
    const double dot = c.axis[0] * (z[0] - o[0]) + c.axis[1] * (z[1] - o[1]) + c.axis[2] * (z[2] - o[2]);
    EXPECT_NEAR(std::abs(dot), 1, 1e-6);
  }
}

TEST(CoilInclination, PolarCapsAreNotCoil) {
  // The same rows with hairpins up to latitude +-80 degrees: the caps add length, not coil.
  const double rho = 0.05;
  const Rows plain = rows(3, rho, false), capped = rows(3, rho, true);
  const auto a = order::coil_inclination(plain.points, rho), b = order::coil_inclination(capped.points, rho);
  EXPECT_NEAR(b.theta, a.theta, 1e-3 * a.theta);
  EXPECT_NEAR(b.coil_fraction, capped.coil_fraction, 2e-3);
  EXPECT_LT(b.coil_fraction, a.coil_fraction - 0.1);
}

TEST(CoilInclination, PlanarRingIsOneRow) {
  // A circle: every node on the equator of its own axis, theta = r / R (one row).
  const double R = 2.5, r = 0.1;
  const auto ring = shapes::sample([&](double t) { return Point{R * std::cos(t), R * std::sin(t), 0.0}; }, 200);
  const auto c = order::coil_inclination(ring, r);
  EXPECT_NEAR(c.theta, r / R, 1e-12);
  EXPECT_NEAR(c.coil_fraction, 1, 1e-12);
}

TEST(CoilInclination, NoRadiusNoValue) {
  const auto ring = shapes::sample([](double t) { return Point{std::cos(t), std::sin(t), 0.0}; }, 50);
  EXPECT_TRUE(std::isnan(order::coil_inclination(ring, 0).theta));
}
