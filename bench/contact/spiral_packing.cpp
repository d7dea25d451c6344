#include "spiral_packing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bench {
namespace {

Vec direction(double phi, double lambda) {
  return {std::sin(phi) * std::cos(lambda), std::sin(phi) * std::sin(lambda), std::cos(phi)};
}
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
Vec unit(const Vec& a) {
  const double l = norm(a);
  return {a[0] / l, a[1] / l, a[2] / l};
}

}  // namespace

std::vector<Vec> double_spiral(int n, double a, double d, double& length) {
  // Fine samples per arm: far more than the nodes and than the turns (about a pi^2 / d).
  const int M = std::max(400000, 100 * n);
  std::vector<double> lambda(std::size_t(M) + 1, 0.0);
  auto rate = [&](double phi) {
    const double rho = a * std::sin(phi);
    // Within a few d of the poles the S's ends lie closer to the next coil than d (down to
    // 0.8 d): there the spacing widens, by 35 % at the pole, 4 % at 3 d.
    const double c = d * (1 + 0.35 * std::exp(-rho * rho / (4 * d * d))) / M_PI;
    return a / c * rho / std::sqrt(rho * rho + c * c);
  };
  const double dphi = M_PI / M;
  for (int i = 1; i <= M; ++i) lambda[i] = lambda[i - 1] + 0.5 * dphi * (rate((i - 1) * dphi) + rate(i * dphi));
  // The closed curve: arm 1 north to south, then arm 2 (longitude + pi) back north.
  std::vector<Vec> fine;
  fine.reserve(2 * std::size_t(M));
  for (int i = 0; i <= M; ++i) fine.push_back(direction(i * dphi, lambda[i]));
  for (int i = M - 1; i >= 1; --i) fine.push_back(direction(i * dphi, lambda[i] + M_PI));
  std::vector<double> s(fine.size() + 1, 0.0);
  for (std::size_t i = 0; i < fine.size(); ++i) s[i + 1] = s[i] + a * norm(sub(fine[(i + 1) % fine.size()], fine[i]));
  length = s.back();
  std::vector<Vec> out;
  out.reserve(std::size_t(n));
  std::size_t j = 0;
  for (int k = 0; k < n; ++k) {
    const double target = length * k / n;
    while (s[j + 1] < target) ++j;
    const double f = (target - s[j]) / (s[j + 1] - s[j]);
    const Vec& p = fine[j];
    const Vec& q = fine[(j + 1) % fine.size()];
    out.push_back(unit({p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]), p[2] + f * (q[2] - p[2])}));
  }
  return out;
}

std::vector<Vec> place_below_surface(const std::vector<Vec>& directions, const std::vector<Vec>& vertices,
                                     const std::vector<std::array<int, 3>>& triangles, double clearance) {
  struct Face {
    Vec v0, e1, e2, normal, axis;
    double cos_cone;
  };
  std::vector<Face> faces;
  faces.reserve(triangles.size());
  for (const auto& t : triangles) {
    Face f;
    f.v0 = vertices[t[0]];
    f.e1 = sub(vertices[t[1]], f.v0);
    f.e2 = sub(vertices[t[2]], f.v0);
    f.normal = unit(cross(f.e1, f.e2));
    if (dot(f.normal, f.v0) < 0) f.normal = {-f.normal[0], -f.normal[1], -f.normal[2]};
    f.axis = unit({f.v0[0] + vertices[t[1]][0] + vertices[t[2]][0], f.v0[1] + vertices[t[1]][1] + vertices[t[2]][1],
                   f.v0[2] + vertices[t[1]][2] + vertices[t[2]][2]});
    f.cos_cone = 1.0;
    for (int k = 0; k < 3; ++k) f.cos_cone = std::min(f.cos_cone, dot(f.axis, unit(vertices[t[k]])));
    faces.push_back(f);
  }
  std::vector<Vec> out;
  out.reserve(directions.size());
  for (const Vec& w : directions) {
    const Face* hit = nullptr;
    for (const Face& f : faces) {
      if (dot(w, f.axis) < f.cos_cone - 1e-12) continue;  // outside the cone of the face's corners
      // Moller-Trumbore from the origin along w.
      const Vec p = cross(w, f.e2);
      const double det = dot(f.e1, p);
      if (std::abs(det) < 1e-300) continue;
      const Vec tv = {-f.v0[0], -f.v0[1], -f.v0[2]};
      const double u = dot(tv, p) / det;
      if (u < -1e-12 || u > 1 + 1e-12) continue;
      const Vec q = cross(tv, f.e1);
      const double v = dot(w, q) / det;
      if (v < -1e-12 || u + v > 1 + 1e-12) continue;
      hit = &f;
      break;
    }
    if (!hit) throw std::runtime_error("place_below_surface: a direction hits no triangle (surface not closed?)");
    const double t = (dot(hit->normal, hit->v0) - clearance) / dot(hit->normal, w);
    out.push_back({t * w[0], t * w[1], t * w[2]});
  }
  return out;
}

}  // namespace bench
