#include "contact_law/friction.hpp"

#include <cmath>
#include <string>

#include <tendril/error.hpp>
#include <tendril/format.hpp>

namespace tendril::contact_law {
namespace {

// The return mapping given the tangent-plane projection P and the normal force; the tangent
// here is d force / d u (u = P (x - anchor)) with F_n fixed; u may leave the plane when P moves.
struct Mapped {
  Vec3 force = Vec3::Zero();
  Mat3 d_u = Mat3::Zero();  // d force / d u (in the plane)
  Vec3 direction = Vec3::Zero();
  FrictionHistory next;
  bool slipping = false;
  double slip = 0, dissipated = 0, magnitude = 0;
};

Mapped return_map(const FrictionCoefficients& mu, double normal_force, double k_t, const Mat3& P,
                  const FrictionHistory& old, const Vec3& x) {
  Mapped m;
  m.next = old;
  const Vec3 u = P * (x - old.anchor);
  const double un = u.norm();
  const double limit = (old.sliding ? mu.mu_d : mu.mu_s) * normal_force;
  if (k_t * un <= limit || un == 0) {
    m.force = -k_t * u;
    m.d_u = -k_t * Mat3::Identity();
    m.next.sliding = false;
    return m;
  }
  const Vec3 dir = u / un;
  const double sliding_force = mu.mu_d * normal_force;
  const double stretch = sliding_force / k_t;  // the spring's stretch after the return
  m.slipping = true;
  m.direction = dir;
  m.magnitude = sliding_force;
  m.force = -sliding_force * dir;
  m.d_u = -sliding_force / un * (Mat3::Identity() - dir * dir.transpose());
  m.slip = un - stretch;
  m.dissipated = sliding_force * m.slip;
  m.next.anchor = x - stretch * dir;
  m.next.sliding = true;
  return m;
}

}  // namespace

void append_history(const FrictionHistory& h, std::vector<double>& out) {
  out.insert(out.end(), {h.anchor.x(), h.anchor.y(), h.anchor.z(), h.sliding ? 1.0 : 0.0});
}

FrictionHistory read_history(const double* v) { return {Vec3(v[0], v[1], v[2]), v[3] != 0}; }

std::size_t history_count(const std::vector<double>& h, std::size_t at, std::size_t per_item, const char* who) {
  const double n = at < h.size() ? h[at] : -1.0;
  const std::size_t room = at < h.size() ? h.size() - at - 1 : 0;
  if (!(n >= 0 && n == std::floor(n)) || (per_item > 0 && n > double(room / per_item)))
    throw Error(std::string(who) + ": the checkpoint's contact history is cut short or malformed (a count of " +
                format_number(n) + " at entry " + std::to_string(at) + ")");
  return std::size_t(n);
}

std::uint64_t history_counter(double value) {
  return value >= 0 && value < 1.8e19 && value == std::floor(value) ? std::uint64_t(value) : 0;
}

FrictionResult friction_lagged(const FrictionCoefficients& mu, const FrictionLag& lag, const FrictionHistory& old,
                               const Vec3& x) {
  const Mat3 P = Mat3::Identity() - lag.normal * lag.normal.transpose();
  const Mapped m = return_map(mu, lag.normal_force, lag.stiffness, P, old, x);
  FrictionResult r;
  r.force = m.force;
  r.tangent = m.d_u * P;  // du/dx = P
  r.next = m.next;
  r.slipping = m.slipping;
  r.slip = m.slip;
  r.dissipated = m.dissipated;
  return r;
}

FrictionResult friction_exact(const FrictionCoefficients& mu, double stiffness, const FrictionHistory& old,
                              const Vec3& x, const Vec3& y, const std::function<NormalOfDistance(double)>& normal_force) {
  const double d = y.norm();
  const Vec3 n = y / d;
  const Mat3 P = Mat3::Identity() - n * n.transpose();
  const NormalOfDistance fn = normal_force(d);
  const Mapped m = return_map(mu, fn.force, stiffness, P, old, x);
  // u = P(y) w with w = x - anchor: du/dx = P, du/dy = -((n.w) P + n w^T P) / d  (dn/dy = P/d).
  const Vec3 w = x - old.anchor;
  const Mat3 du_dy = -(n.dot(w) * P + n * (w.transpose() * P)) / d;
  FrictionResult r;
  r.force = m.force;
  r.tangent = m.d_u * P;
  r.tangent_normal = m.d_u * du_dy;
  // In slip the magnitude mu_d F_n(|y|) also moves: d(-mu_d F_n dir)/dy adds -mu_d dir dF_n/dy.
  if (m.slipping) r.tangent_normal -= mu.mu_d * fn.d_distance * m.direction * n.transpose();
  r.next = m.next;
  r.slipping = m.slipping;
  r.slip = m.slip;
  r.dissipated = m.dissipated;
  return r;
}

FrictionResult friction_exact(const FrictionCoefficients& mu, double stiffness, const FrictionHistory& old,
                              const Vec3& x, const std::function<NormalOfDistance(double)>& normal_force) {
  FrictionResult r = friction_exact(mu, stiffness, old, x, x, normal_force);
  r.tangent += r.tangent_normal;
  r.tangent_normal.setZero();
  return r;
}

FrictionHistory carry_over(const FrictionHistory& committed, const Vec3& x_end, const Vec3& x_begin, const Vec3& normal) {
  const Vec3 u = x_end - committed.anchor;
  const Vec3 pu = u - normal * normal.dot(u);
  FrictionHistory h = committed;
  const double len = pu.norm();
  // The stretch keeps its length; a stretch normal to the new plane (or none) is dropped.
  h.anchor = len > 0 ? Vec3(x_begin - (u.norm() / len) * pu) : x_begin;
  return h;
}

FrictionHistory in_plane(const FrictionHistory& h, const Vec3& x, const Vec3& normal) {
  const Vec3 u = x - h.anchor;
  FrictionHistory out = h;
  out.anchor = x - (u - normal * normal.dot(u));
  return out;
}

}  // namespace tendril::contact_law
