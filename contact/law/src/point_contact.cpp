#include "contact_law/point_contact.hpp"

namespace tendril::contact_law {

PointLaw make_point_law(const Elastic& body, const Elastic& surface, double radius, const Damping& damping,
                        double effective_mass, const FrictionCoefficients& mu) {
  PointLaw law;
  law.radius = radius;
  law.effective_radius = radius;
  law.k = hertz_constant(effective_modulus(body, surface), radius);
  law.damping = damping;
  law.effective_mass = effective_mass;
  law.mu = mu;
  law.shear_modulus = effective_shear_modulus(body, surface);
  return law;
}

void append_lag(const PointLag& lag, std::vector<double>& out) {
  const FrictionLag& f = lag.friction;
  out.insert(out.end(), {f.normal.x(), f.normal.y(), f.normal.z(), f.normal_force, f.stiffness, lag.touching ? 1.0 : 0.0});
}

PointLag read_lag(const double* v) {
  PointLag lag;
  lag.friction.normal = Vec3(v[0], v[1], v[2]);
  lag.friction.normal_force = v[3];
  lag.friction.stiffness = v[4];
  lag.touching = v[5] != 0;
  return lag;
}

PointLag begin_point_step(const PointLaw& law, const SurfaceDistance& d, const Vec3* v) {
  PointLag lag;
  lag.friction.normal = d.normal;
  const double delta = law.radius - d.distance;
  if (!(delta > 0)) return lag;
  const double rate = v ? -d.normal.dot(*v) : 0.0;
  lag.touching = true;
  lag.friction.normal_force = kelvin_voigt(law.k, law.damping, delta, rate, law.effective_mass).force;
  lag.friction.stiffness = mindlin_tangential_stiffness(law.shear_modulus, law.effective_radius, delta);
  return lag;
}

PointResult evaluate_point(const PointLaw& law, const PointLag& lag, const FrictionHistory& history, const Vec3& x,
                           const SurfaceDistance& d, const Vec3* v, const SectionPoint* section) {
  PointResult r;
  r.friction.next = history;
  r.delta = law.radius - d.distance;
  if (r.delta > 0) {
    r.active = true;
    const double rate = v ? -d.normal.dot(*v) : 0.0;
    const NormalForce f = kelvin_voigt(law.k, law.damping, r.delta, rate, law.effective_mass);
    r.energy = hertz(law.k, r.delta).energy;
    r.normal_force = f.force;
    r.damping_power = f.dissipation;
    r.force = f.force * d.normal;
    r.stiffness = f.d_delta * d.normal * d.normal.transpose() - f.force * d.hessian;
    if (v && f.d_rate != 0) r.stiffness += f.d_rate * d.normal * (d.hessian * *v).transpose();
  }
  if (lag.touching && law.mu.mu_s > 0 && lag.friction.normal_force > 0) {
    r.friction_evaluated = true;
    const bool rotates = section && section->rotates;
    r.slip_point = rotates ? Vec3(x + section->arm * section->m) : x;
    r.friction = friction_lagged(law.mu, lag.friction, history, r.slip_point);
    r.force += r.friction.force;
    r.stiffness -= r.friction.tangent;
    if (rotates) {
      const double c = 1;
      const SectionTerms t = section_terms(&c, section, 1, r.friction, true);
      r.rotates = true;
      r.moment = t.moment;
      r.K_xe = t.K_xe;
      r.K_ex = t.K_ex;
      r.K_ee = t.K_ee;
    }
  }
  return r;
}

}  // namespace tendril::contact_law
