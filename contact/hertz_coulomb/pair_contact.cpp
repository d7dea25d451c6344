#include "pair_contact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "capsule_line.hpp"
#include "distance_derivatives.hpp"
#include "point_triangle.hpp"
#include "primitive_distance.hpp"
#include "segment_distance.hpp"

namespace tendril::hertz_coulomb {

int pair_vertices(PairType type) {
  switch (type) {
    case PairType::capsule_capsule: return 4;
    case PairType::capsule_sheet: return 5;
    case PairType::sheet_sheet: return 6;
  }
  throw std::logic_error("pair_vertices: unknown pair type");
}

ClosestPair closest(PairType type, const Vec3* x) {
  switch (type) {
    case PairType::capsule_capsule: return segment_segment(x[0], x[1], x[2], x[3]);
    case PairType::capsule_sheet: return segment_triangle(x[0], x[1], x[2], x[3], x[4]);
    case PairType::sheet_sheet: return triangle_triangle(x, x + 3);
  }
  throw std::logic_error("closest: unknown pair type");
}

PairLaw make_pair_law(PairType type, const Elastic& a, const Elastic& b, double size_a, double size_b,
                      const Damping& damping, double effective_mass, const FrictionCoefficients& mu) {
  PairLaw law;
  law.effective_radius = effective_radius(type, size_a, size_b);
  law.k = hertz_constant(effective_modulus(a, b), law.effective_radius);
  law.offset = type == PairType::capsule_capsule ? size_a + size_b
               : type == PairType::capsule_sheet ? size_a + 0.5 * size_b
                                                 : 0.5 * (size_a + size_b);
  law.damping = damping;
  law.effective_mass = effective_mass;
  law.mu = mu;
  law.shear_modulus = effective_shear_modulus(a, b);
  return law;
}

namespace {

// d(distance)/dt = grad d . v
double distance_rate(const Eigen::VectorXd& grad, const Vec3* v, int n) {
  if (!v) return 0;
  double r = 0;
  for (int k = 0; k < n; ++k) r += grad.segment<3>(3 * k).dot(v[k]);
  return r;
}

// The samples of a capsule–sheet pair, each with its closest point on the triangle and its
// weight (capsule_line.hpp).
template <class F>
void for_each_sample(const CapsuleSampling& sampling, const Vec3* x, F&& f) {
  for (int q = 0; q < sampling.samples(); ++q) f(sample_triangle(sampling.parameter(q), x), sampling.weight(q));
}

PairLag begin_line_step(const PairLaw& law, const Vec3* x, const Vec3* v) {
  PairLag lag;
  // capsule–sheet: R* is the capsule's radius (hertz.hpp).
  lag.sampling = capsule_sampling((x[1] - x[0]).norm(), law.effective_radius);
  double force = 0, stiffness = 0, line_k = 0, nearest = INFINITY;
  std::array<double, max_pair_vertices> weights{};
  Vec3 normal = Vec3::Zero();
  // Not touching: the nearest sample's points, which the next step's carry-over starts from.
  for_each_sample(lag.sampling, x, [&](const ClosestPair& p, double) {
    if (p.distance > 0 && p.distance < nearest) {
      nearest = p.distance;
      lag.weights = p.c;
      lag.friction.normal = (p.point_a - p.point_b) / p.distance;
    }
  });
  for_each_sample(lag.sampling, x, [&](const ClosestPair& p, double w) {
    const double delta = law.offset - p.distance;
    if (!(delta > 0 && p.distance > 0)) return;
    const double rate = -distance_rate(distance_gradient(p), v, 5);
    const double f = kelvin_voigt(w * law.k, law.damping, delta, rate, law.effective_mass).force;
    if (!(f > 0)) return;
    force += f;
    for (int k = 0; k < 5; ++k) weights[k] += f * p.c[k];
    normal += f * (p.point_a - p.point_b) / p.distance;
    stiffness += w * mindlin_tangential_stiffness(law.shear_modulus, law.effective_radius, delta);
    line_k += w * law.k;
  });
  if (force > 0 && normal.norm() > 0) {
    for (int k = 0; k < 5; ++k) lag.weights[k] = weights[k] / force;
    lag.touching = true;
    lag.friction.normal = normal.normalized();
    lag.friction.normal_force = force;
    lag.friction.stiffness = stiffness;
    lag.line_stiffness = line_k;
  }
  return lag;
}

// The normal part of a capsule–sheet pair: the sum over its samples.
void evaluate_line(const PairLaw& law, const PairLag& lag, const Vec3* x, const Vec3* v, PairResult& r) {
  const int n = 5, dofs = 3 * n;
  if (!may_touch(PairType::capsule_sheet, x, law.offset)) {
    r.delta = law.offset - distance_lower_bound(PairType::capsule_sheet, x);
    return;
  }
  double deepest = -INFINITY, depth_sum = 0;
  Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
  Eigen::VectorXd vel;
  if (v) {
    vel.resize(dofs);
    for (int k = 0; k < n; ++k) vel.segment<3>(3 * k) = v[k];
  }
  for_each_sample(lag.sampling, x, [&](const ClosestPair& p, double w) {
    const double delta = law.offset - p.distance;
    deepest = std::max(deepest, delta);
    if (!(delta > 0 && p.distance > 0)) return;
    const DistanceDerivatives d = distance_derivatives(p, x);
    const double rate = -distance_rate(d.gradient, v, n);
    const NormalForce f = kelvin_voigt(w * law.k, law.damping, delta, rate, law.effective_mass);
    r.active = true;
    r.energy += hertz(w * law.k, delta).energy;
    r.normal_force += f.force;
    r.damping_power += f.dissipation;
    r.force += f.force * d.gradient;
    r.stiffness += f.d_delta * d.gradient * d.gradient.transpose() - f.force * d.hessian;
    if (v && f.d_rate != 0) {
      r.stiffness += f.d_rate * d.gradient * (d.hessian * vel).transpose();
      r.damping += f.d_rate * d.gradient * d.gradient.transpose();
    }
    depth_sum += delta;
    point += delta * p.point_a;
    normal += delta * d.normal;
  });
  r.delta = std::isfinite(deepest) ? deepest : law.offset - distance_lower_bound(PairType::capsule_sheet, x);
  if (r.active) {
    r.point = point / depth_sum;
    r.normal = normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3::Zero();
  }
}

}  // namespace

Vec3 relative_position(const PairLag& lag, const Vec3* x, int vertices) {
  Vec3 r = Vec3::Zero();
  for (int k = 0; k < vertices; ++k) r += lag.weights[k] * x[k];
  return r;
}

PairLag begin_pair_step(PairType type, const PairLaw& law, const Vec3* x, const Vec3* v) {
  if (type == PairType::capsule_sheet) return begin_line_step(law, x, v);
  const int n = pair_vertices(type);
  const ClosestPair pair = closest(type, x);
  PairLag lag;
  lag.weights = pair.c;
  const double delta = law.offset - pair.distance;
  if (!(pair.distance > 0)) return lag;  // crossed middle surfaces: no normal to lag
  lag.friction.normal = (pair.point_a - pair.point_b) / pair.distance;
  if (delta <= 0) return lag;
  const double rate = -distance_rate(distance_gradient(pair), v, n);
  lag.touching = true;
  lag.friction.normal_force = kelvin_voigt(law.k, law.damping, delta, rate, law.effective_mass).force;
  lag.friction.stiffness = mindlin_tangential_stiffness(law.shear_modulus, law.effective_radius, delta);
  return lag;
}

Sections pair_sections(PairType type, const PairLag& lag, double radius_a, double radius_b, const bool* rotates,
                       const Vec3* m) {
  Sections out{};
  const int n = pair_vertices(type), na = type == PairType::sheet_sheet ? 3 : 2;
  for (int k = 0; k < n; ++k) {
    const double rho = k < na ? -radius_a : radius_b;
    out[k].rotates = rotates[k] && rho != 0;
    out[k].arm = lag.weights[k] * rho;
    out[k].m = m[k];
  }
  return out;
}

Vec3 slip_position(const PairLag& lag, const Vec3* x, int vertices, const SectionPoint* sections) {
  const Vec3 y = relative_position(lag, x, vertices);
  return sections ? Vec3(y + contact_law::section_offset(sections, vertices)) : y;
}

double distance_lower_bound(PairType type, const Vec3* x) {
  const int n = pair_vertices(type), na = type == PairType::sheet_sheet ? 3 : 2;
  Eigen::Vector3d alo = x[0], ahi = x[0], blo = x[na], bhi = x[na];
  for (int k = 1; k < na; ++k) alo = alo.cwiseMin(x[k]), ahi = ahi.cwiseMax(x[k]);
  for (int k = na + 1; k < n; ++k) blo = blo.cwiseMin(x[k]), bhi = bhi.cwiseMax(x[k]);
  const Eigen::Vector3d gap = (blo - ahi).cwiseMax(alo - bhi).cwiseMax(0.0);
  return gap.norm();
}

bool may_touch(PairType type, const Vec3* x, double offset) { return distance_lower_bound(type, x) < offset; }

PairResult evaluate_pair(PairType type, const PairLaw& law, const PairLag& lag, const FrictionHistory& history,
                         const Vec3* x, const Vec3* v, FrictionTangent tangent, const SectionPoint* sections) {
  const int n = pair_vertices(type), dofs = 3 * n;
  PairResult r;
  r.force = Eigen::VectorXd::Zero(dofs);
  r.stiffness = Eigen::MatrixXd::Zero(dofs, dofs);
  r.damping = Eigen::MatrixXd::Zero(dofs, dofs);
  r.friction.next = history;

  const bool line = type == PairType::capsule_sheet;
  if (line) evaluate_line(law, lag, x, v, r);
  const bool close = !line && may_touch(type, x, law.offset);
  const ClosestPair pair = close ? closest(type, x) : ClosestPair{};
  if (!line) r.delta = law.offset - (close ? pair.distance : distance_lower_bound(type, x));
  if (close && r.delta > 0 && pair.distance > 0) {
    r.active = true;
    r.point = pair.point_a;
    r.normal = (pair.point_a - pair.point_b) / pair.distance;
    const DistanceDerivatives d = distance_derivatives(pair, x);
    const double rate = -distance_rate(d.gradient, v, n);  // d delta / dt
    const NormalForce f = kelvin_voigt(law.k, law.damping, r.delta, rate, law.effective_mass);
    r.energy = hertz(law.k, r.delta).energy;
    r.normal_force = f.force;
    r.damping_power = f.dissipation;
    // Vertex force F_n grad d; delta = offset - d, rate = -grad d . v.
    r.force = f.force * d.gradient;
    r.stiffness = f.d_delta * d.gradient * d.gradient.transpose() - f.force * d.hessian;
    if (v && f.d_rate != 0) {
      Eigen::VectorXd vel(dofs);
      for (int k = 0; k < n; ++k) vel.segment<3>(3 * k) = v[k];
      // d rate / d x = -H_d v
      r.stiffness += f.d_rate * d.gradient * (d.hessian * vel).transpose();
      r.damping = f.d_rate * d.gradient * d.gradient.transpose();
    }
  }

  if (lag.touching && law.mu.mu_s > 0 && lag.friction.normal_force > 0) {
    r.friction_evaluated = true;
    const Vec3 y = relative_position(lag, x, n);
    const Vec3 xs = slip_position(lag, x, n, sections);
    if (tangent == FrictionTangent::lagged) {
      r.friction = friction_lagged(law.mu, lag.friction, history, xs);
    } else {
      // A line contact's normal force as a function of its load centre's distance: the touching
      // samples' constants together (the sum of the samples' forces at equal depths).
      const double k = line ? lag.line_stiffness : law.k, offset = law.offset;
      r.friction = friction_exact(law.mu, lag.friction.stiffness, history, xs, y, [k, offset](double d) {
        const HertzResponse h = hertz(k, offset - d);
        return NormalOfDistance{h.force, -h.stiffness};
      });
    }
    const Mat3 T = r.friction.tangent + r.friction.tangent_normal;  // dx_slip/dx_k = dy/dx_k = w_k
    for (int k = 0; k < n; ++k) {
      r.force.segment<3>(3 * k) += lag.weights[k] * r.friction.force;
      for (int l = 0; l < n; ++l) r.stiffness.block<3, 3>(3 * k, 3 * l) -= lag.weights[k] * lag.weights[l] * T;
    }
    if (sections) {
      const contact_law::SectionTerms t =
          contact_law::section_terms(lag.weights.data(), sections, n, r.friction, tangent == FrictionTangent::lagged);
      r.rotations = true;
      r.moment = t.moment;
      r.K_xe = t.K_xe;
      r.K_ex = t.K_ex;
      r.K_ee = t.K_ee;
    }
  }
  return r;
}

}  // namespace tendril::hertz_coulomb
