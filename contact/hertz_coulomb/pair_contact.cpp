#include "pair_contact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "capsule_line.hpp"
#include "crossing_guard.hpp"
#include "distance_derivatives.hpp"
#include "point_triangle.hpp"
#include "primitive_distance.hpp"
#include "segment_distance.hpp"
#include "sheet_pair.hpp"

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
  law.size_a = size_a;
  law.size_b = size_b;
  return law;
}

HertzResponse elastic_normal(const PairLaw& law, double k, double delta) {
  HertzResponse h = hertz(k, delta);
  const HertzResponse b = deep_barrier(law.barrier, k, law.offset, delta);
  h.energy += b.energy;
  h.force += b.force;
  h.stiffness += b.stiffness;
  return h;
}

NormalForce normal_force(const PairLaw& law, double k, double delta, double rate) {
  return kelvin_voigt(k, law.damping, delta, rate, law.effective_mass, deep_barrier(law.barrier, k, law.offset, delta));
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

// The samples of a capsule–capsule pair's line law: each capsule's against the other, with half
// their weights (capsule_pair.hpp). f(closest pair, Hertz constant, weight, R*).
struct CapsuleSampleConstants {
  double k_a, k_b, radius_a, radius_b;  // per unit weight; the samples' R*
};
CapsuleSampleConstants capsule_sample_constants(const PairLaw& law) {
  // k = 4/3 E* sqrt(R*): the samples' constants scale with the square root of their R*.
  const double ra = sample_radius(law.size_a, law.size_b), rb = sample_radius(law.size_b, law.size_a);
  return {0.5 * law.k * std::sqrt(ra / law.effective_radius), 0.5 * law.k * std::sqrt(rb / law.effective_radius), ra, rb};
}
template <class F>
void for_each_capsule_sample(const PairLag& lag, const PairLaw& law, const Vec3* x, F&& f) {
  const CapsuleSampleConstants k = capsule_sample_constants(law);
  for (int q = 0; q < lag.sampling.samples(); ++q)
    f(sample_on_a(lag.sampling.parameter(q), x), lag.sampling.weight(q) * k.k_a, 0.5 * lag.sampling.weight(q), k.radius_a);
  for (int q = 0; q < lag.sampling_b.samples(); ++q)
    f(sample_on_b(lag.sampling_b.parameter(q), x), lag.sampling_b.weight(q) * k.k_b, 0.5 * lag.sampling_b.weight(q),
      k.radius_b);
}

// The samples of a sheet–sheet pair: each triangle's rule points against the other triangle,
// with half their weights (sheet_pair.hpp). f(closest pair, the sample's law, its share). A
// sample's Hertz constant is share * k and its dashpot the pair's scaled by the share (the
// coefficient, or the effective mass of the restitution form), so that at uniform overlap the
// samples add up to the single contact the pair was before, dashpot included (and the deep
// barrier, which is proportional to k).
PairLaw sheet_sample_law(const PairLaw& law, double share) {
  PairLaw s = law;
  s.damping.coefficient *= share;
  s.effective_mass *= share;
  return s;
}
template <class F>
void for_each_sheet_sample(const PairLaw& law, const Vec3* x, F&& f) {
  for (const SheetSample& q : sheet_rule()) {
    const double share = 0.5 * q.weight;
    const PairLaw ql = sheet_sample_law(law, share);
    f(sheet_sample_on_a(q, x), ql, share);
    f(sheet_sample_on_b(q, x), ql, share);
  }
}

// The friction data of a set of touching contacts: their load centre.
struct LoadCentre {
  double force = 0, stiffness = 0, line_k = 0;
  std::array<double, max_pair_vertices> weights{};
  Vec3 normal = Vec3::Zero();
  // One contact: its closest pair, Hertz constant k, and Mindlin's k_t at its R* times weight.
  void add(const ClosestPair& p, double k, double weight, double radius, const PairLaw& law, const Vec3* v, int n,
           double factor = 1.0) {
    const double delta = law.offset - p.distance;
    if (!(delta > 0 && p.distance > 0)) return;
    const double rate = -distance_rate(distance_gradient(p), v, n);
    const double f = factor * normal_force(law, k, delta, rate).force;
    if (!(f > 0)) return;
    force += f;
    for (int j = 0; j < n; ++j) weights[j] += f * p.c[j];
    normal += f * (p.point_a - p.point_b) / p.distance;
    stiffness += factor * weight * mindlin_tangential_stiffness(law.shear_modulus, radius, delta);
    line_k += factor * k;
  }
  void into(PairLag& lag, int n) const {
    if (!(force > 0 && normal.norm() > 0)) return;
    for (int j = 0; j < n; ++j) lag.weights[j] = weights[j] / force;
    lag.touching = true;
    lag.friction.normal = normal.normalized();
    lag.friction.normal_force = force;
    lag.friction.stiffness = stiffness;
    lag.line_stiffness = line_k;
  }
};

PairLag begin_line_step(const PairLaw& law, const Vec3* x, const Vec3* v) {
  PairLag lag;
  // capsule–sheet: R* is the capsule's radius (hertz.hpp).
  lag.sampling = capsule_sampling((x[1] - x[0]).norm(), law.effective_radius);
  double nearest = INFINITY;
  LoadCentre centre;
  // One pass over the samples (each is a point-triangle query).
  for_each_sample(lag.sampling, x, [&](const ClosestPair& p, double w) {
    // Not touching: the nearest sample's points, which the next step's carry-over starts from.
    if (p.distance > 0 && p.distance < nearest) {
      nearest = p.distance;
      lag.weights = p.c;
      lag.friction.normal = (p.point_a - p.point_b) / p.distance;
    }
    centre.add(p, w * law.k, w, law.effective_radius, law, v, 5);
  });
  centre.into(lag, 5);
  return lag;
}

// Sheet–sheet: friction at the samples' load centre; not touching, the nearest sample's points.
PairLag begin_sheet_pair_step(const PairLaw& law, const Vec3* x, const Vec3* v) {
  PairLag lag;
  double nearest = INFINITY;
  LoadCentre centre;
  for_each_sheet_sample(law, x, [&](const ClosestPair& p, const PairLaw& ql, double share) {
    if (p.distance > 0 && p.distance < nearest) {
      nearest = p.distance;
      lag.weights = p.c;
      lag.friction.normal = (p.point_a - p.point_b) / p.distance;
    }
    centre.add(p, share * law.k, share, law.effective_radius, ql, v, 6);
  });
  centre.into(lag, 6);
  return lag;
}

// pair: closest(type, x).
PairLag begin_point_step(PairType type, const PairLaw& law, const ClosestPair& pair, const Vec3* v) {
  const int n = pair_vertices(type);
  PairLag lag;
  lag.weights = pair.c;
  const double delta = law.offset - pair.distance;
  if (!(pair.distance > 0)) return lag;  // crossed middle surfaces: no normal to lag
  lag.friction.normal = (pair.point_a - pair.point_b) / pair.distance;
  if (delta <= 0) return lag;
  const double rate = -distance_rate(distance_gradient(pair), v, n);
  lag.touching = true;
  lag.friction.normal_force = normal_force(law, law.k, delta, rate).force;
  lag.friction.stiffness = mindlin_tangential_stiffness(law.shear_modulus, law.effective_radius, delta);
  lag.line_stiffness = law.k;
  return lag;
}

// Capsule–capsule: the point law's lag where the pair crosses; else the load centre of the
// point contact and the samples, weighted (1 - beta) and beta.
PairLag begin_capsule_pair_step(const PairLaw& law, const Vec3* x, const Vec3* v, const ClosestPair& pair) {
  PairLag lag = begin_point_step(PairType::capsule_capsule, law, pair, v);
  lag.sampling = capsule_sampling((x[1] - x[0]).norm(), law.size_a);
  lag.sampling_b = capsule_sampling((x[3] - x[2]).norm(), law.size_b);
  const double beta = capsule_blend_value(x);
  if (beta == 0) return lag;
  LoadCentre centre;
  if (beta < 1)
    centre.add(pair, law.k, 1.0, law.effective_radius, law, v, 4, 1.0 - beta);
  for_each_capsule_sample(lag, law, x, [&](const ClosestPair& p, double k, double w, double radius) {
    centre.add(p, k, w, radius, law, v, 4, beta);
  });
  lag.touching = false;
  lag.friction.normal_force = lag.friction.stiffness = lag.line_stiffness = 0;
  centre.into(lag, 4);
  return lag;
}

// The normal part of a pair: Hertz springs with Kelvin–Voigt dashpots, one per contact (the
// point law) or per sample (the line laws), summed.
struct NormalPart {
  explicit NormalPart(int dofs)
      : force(Eigen::VectorXd::Zero(dofs)),
        elastic_force(Eigen::VectorXd::Zero(dofs)),
        stiffness(Eigen::MatrixXd::Zero(dofs, dofs)),
        damping(Eigen::MatrixXd::Zero(dofs, dofs)) {}
  bool active = false;
  double energy = 0, normal_force = 0, damping_power = 0;
  double depth_sum = 0;  // the records' point and normal: depth-weighted means
  Vec3 point_sum = Vec3::Zero(), normal_sum = Vec3::Zero();
  Eigen::VectorXd force, elastic_force;  // on the vertices; elastic_force = -dE/dx
  Eigen::MatrixXd stiffness, damping;

  // One Hertz contact of constant k at closest pair p; vel: the vertices' velocities (or null).
  void add(const ClosestPair& p, double k, const PairLaw& law, const Vec3* x, const Vec3* v, const Eigen::VectorXd* vel,
           int n) {
    const double delta = law.offset - p.distance;
    if (!(delta > 0 && p.distance > 0)) return;
    const DistanceDerivatives d = distance_derivatives(p, x);
    const double rate = -distance_rate(d.gradient, v, n);  // d delta / dt
    const NormalForce f = hertz_coulomb::normal_force(law, k, delta, rate);
    const HertzResponse e = elastic_normal(law, k, delta);
    active = true;
    energy += e.energy;
    normal_force += f.force;
    damping_power += f.dissipation;
    // Vertex force F_n grad d; delta = offset - d, rate = -grad d . v.
    force += f.force * d.gradient;
    elastic_force += e.force * d.gradient;
    stiffness += f.d_delta * d.gradient * d.gradient.transpose() - f.force * d.hessian;
    if (vel && f.d_rate != 0) {
      // d rate / d x = -H_d v
      stiffness += f.d_rate * d.gradient * (d.hessian * *vel).transpose();
      damping += f.d_rate * d.gradient * d.gradient.transpose();
    }
    depth_sum += delta;
    point_sum += delta * p.point_a;
    normal_sum += delta * d.normal;
  }
  void into(PairResult& r) const {
    r.active = active;
    r.energy = energy;
    r.normal_force = normal_force;
    r.damping_power = damping_power;
    r.force = force;
    r.stiffness = stiffness;
    r.damping = damping;
    if (active) {
      r.point = point_sum / depth_sum;
      r.normal = normal_sum.norm() > 0 ? Vec3(normal_sum.normalized()) : Vec3::Zero();
    }
  }
};

Eigen::VectorXd stacked(const Vec3* v, int n) {
  Eigen::VectorXd out(3 * n);
  for (int k = 0; k < n; ++k) out.segment<3>(3 * k) = v[k];
  return out;
}

// The normal part of a capsule–sheet pair: the sum over its samples.
void evaluate_line(const PairLaw& law, const PairLag& lag, const Vec3* x, const Vec3* v, PairResult& r) {
  const int n = 5;
  if (!may_touch(PairType::capsule_sheet, x, law.offset)) {
    r.delta = law.offset - distance_lower_bound(PairType::capsule_sheet, x);
    return;
  }
  const Eigen::VectorXd vel = v ? stacked(v, n) : Eigen::VectorXd();
  NormalPart part(3 * n);
  double deepest = -INFINITY;
  for_each_sample(lag.sampling, x, [&](const ClosestPair& p, double w) {
    deepest = std::max(deepest, law.offset - p.distance);
    part.add(p, w * law.k, law, x, v, v ? &vel : nullptr, n);
  });
  part.into(r);
  r.delta = std::isfinite(deepest) ? deepest : law.offset - distance_lower_bound(PairType::capsule_sheet, x);
}

// The normal part of a sheet–sheet pair: the sum over both triangles' samples.
void evaluate_sheet_pair(const PairLaw& law, const Vec3* x, const Vec3* v, PairResult& r) {
  const int n = 6;
  if (!may_touch(PairType::sheet_sheet, x, law.offset)) {
    r.delta = law.offset - distance_lower_bound(PairType::sheet_sheet, x);
    return;
  }
  const Eigen::VectorXd vel = v ? stacked(v, n) : Eigen::VectorXd();
  NormalPart part(3 * n);
  double deepest = -INFINITY;
  for_each_sheet_sample(law, x, [&](const ClosestPair& p, const PairLaw& ql, double share) {
    deepest = std::max(deepest, law.offset - p.distance);
    part.add(p, share * law.k, ql, x, v, v ? &vel : nullptr, n);
  });
  // The crossing guard (sheet_pair.hpp, crossing_guard.hpp): barriers on the two triangles'
  // vertex–face and edge–edge distances where they come within a tenth of the thinner
  // sheet's thickness.
  if (law.barrier.reach > 0) {
    const DeepBarrier guard = sheet_crossing_guard(law.offset, std::min(law.size_a, law.size_b));
    if (distance_lower_bound(PairType::sheet_sheet, x) < guard.reach) {
      const GuardResult g = crossing_guard(guard, law.k, law.offset, x);
      if (g.active) {
        part.active = true;
        part.energy += g.energy;
        part.normal_force += g.normal_force;
        part.force += g.force;
        part.elastic_force += g.force;
        part.stiffness += g.stiffness;
        deepest = std::max(deepest, g.deepest);
      }
    }
  }
  part.into(r);
  r.delta = deepest;
}

// The point law of a capsule–capsule pair (where it crosses).
void evaluate_point(PairType type, const PairLaw& law, const Vec3* x, const Vec3* v, PairResult& r) {
  const int n = pair_vertices(type);
  if (!may_touch(type, x, law.offset)) {
    r.delta = law.offset - distance_lower_bound(type, x);
    return;
  }
  const ClosestPair pair = closest(type, x);
  r.delta = law.offset - pair.distance;
  const Eigen::VectorXd vel = v ? stacked(v, n) : Eigen::VectorXd();
  NormalPart part(3 * n);
  part.add(pair, law.k, law, x, v, v ? &vel : nullptr, n);
  if (part.active) part.into(r);
}

// Capsule–capsule: (1 - beta) point + beta line, with the blend's own terms (capsule_pair.hpp).
void evaluate_capsule_pair(const PairLaw& law, const PairLag& lag, const Vec3* x, const Vec3* v, PairResult& r) {
  const int n = 4;
  if (!may_touch(PairType::capsule_capsule, x, law.offset)) {
    r.delta = law.offset - distance_lower_bound(PairType::capsule_capsule, x);
    return;
  }
  const CapsuleBlend b = capsule_blend(x);
  if (b.beta == 0) return evaluate_point(PairType::capsule_capsule, law, x, v, r);
  const ClosestPair pair = closest(PairType::capsule_capsule, x);
  r.delta = law.offset - pair.distance;
  const Eigen::VectorXd vel = v ? stacked(v, n) : Eigen::VectorXd();
  const Eigen::VectorXd* velp = v ? &vel : nullptr;
  NormalPart point(3 * n), line(3 * n);
  if (b.beta < 1) point.add(pair, law.k, law, x, v, velp, n);
  for_each_capsule_sample(lag, law, x, [&](const ClosestPair& p, double k, double, double) {
    line.add(p, k, law, x, v, velp, n);
  });
  if (!point.active && !line.active) return;
  const double beta = b.beta, dE = line.energy - point.energy;
  NormalPart blend(3 * n);
  blend.active = true;
  blend.energy = (1 - beta) * point.energy + beta * line.energy;
  blend.normal_force = (1 - beta) * point.normal_force + beta * line.normal_force;
  blend.damping_power = (1 - beta) * point.damping_power + beta * line.damping_power;
  blend.force = (1 - beta) * point.force + beta * line.force - dE * b.gradient;
  // K = -d force / dx, the elastic energies' gradients being -elastic_force.
  blend.stiffness = (1 - beta) * point.stiffness + beta * line.stiffness -
                    (line.force - point.force) * b.gradient.transpose() -
                    b.gradient * (line.elastic_force - point.elastic_force).transpose() + dE * b.hessian;
  blend.damping = (1 - beta) * point.damping + beta * line.damping;
  blend.depth_sum = (1 - beta) * point.depth_sum + beta * line.depth_sum;
  blend.point_sum = (1 - beta) * point.point_sum + beta * line.point_sum;
  blend.normal_sum = (1 - beta) * point.normal_sum + beta * line.normal_sum;
  if (!(blend.depth_sum > 0)) blend.depth_sum = 1, blend.point_sum = pair.point_a, blend.normal_sum = Vec3::Zero();
  blend.into(r);
}

}  // namespace

Vec3 relative_position(const PairLag& lag, const Vec3* x, int vertices) {
  Vec3 r = Vec3::Zero();
  for (int k = 0; k < vertices; ++k) r += lag.weights[k] * x[k];
  return r;
}

PairLag begin_pair_step(PairType type, const PairLaw& law, const Vec3* x, const Vec3* v, const ClosestPair* known) {
  if (type == PairType::capsule_sheet) return begin_line_step(law, x, v);
  if (type == PairType::sheet_sheet) return begin_sheet_pair_step(law, x, v);
  return begin_capsule_pair_step(law, x, v, known ? *known : closest(type, x));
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

bool certainly_farther(PairType type, const Vec3* x, double reach) {
  const int n = pair_vertices(type), na = type == PairType::sheet_sheet ? 3 : 2;
  Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
  for (int k = 0; k < na; ++k) ca += x[k];
  for (int k = na; k < n; ++k) cb += x[k];
  ca /= na;
  cb /= n - na;
  const double length = (cb - ca).norm();
  if (!(length > 0)) return false;
  const Vec3 axis = (cb - ca) / length;
  double a_max = -INFINITY, b_min = INFINITY, size = 0;
  for (int k = 0; k < n; ++k) {
    const double p = axis.dot(x[k] - ca);
    if (k < na) a_max = std::max(a_max, p);
    else b_min = std::min(b_min, p);
    size = std::max(size, (x[k] - ca).norm());
  }
  // Rounding, here and in the exact distance, is far below this margin.
  const double margin = 1e-9 * (size + ca.norm());
  return b_min - a_max > reach + margin;
}

PairResult evaluate_pair(PairType type, const PairLaw& law, const PairLag& lag, const FrictionHistory& history,
                         const Vec3* x, const Vec3* v, FrictionTangent tangent, const SectionPoint* sections) {
  const int n = pair_vertices(type), dofs = 3 * n;
  PairResult r;
  r.force = Eigen::VectorXd::Zero(dofs);
  r.stiffness = Eigen::MatrixXd::Zero(dofs, dofs);
  r.damping = Eigen::MatrixXd::Zero(dofs, dofs);
  r.friction.next = history;

  if (type == PairType::capsule_sheet) evaluate_line(law, lag, x, v, r);
  else if (type == PairType::capsule_capsule) evaluate_capsule_pair(law, lag, x, v, r);
  else evaluate_sheet_pair(law, x, v, r);

  if (friction_applies(law, lag)) {
    r.friction_evaluated = true;
    const Vec3 y = relative_position(lag, x, n);
    const Vec3 xs = slip_position(lag, x, n, sections);
    if (tangent == FrictionTangent::lagged) {
      r.friction = friction_lagged(law.mu, lag.friction, history, xs);
    } else {
      // A line contact's normal force as a function of its load centre's distance: the touching
      // samples' constants together (the sum of the samples' forces at equal depths).
      const double k = lag.line_stiffness, offset = law.offset;
      r.friction = friction_exact(law.mu, lag.friction.stiffness, history, xs, y, [&law, k, offset](double d) {
        const HertzResponse h = elastic_normal(law, k, offset - d);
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
