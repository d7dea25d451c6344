#pragma once
// One body point against a rigid surface: the Hertz spring with its Kelvin–Voigt dashpot along
// the surface normal and Coulomb friction in its tangent plane, from the surface's distance
// field at the point. The point stands for a sphere of radius r (the body's contact radius:
// a filament's section radius, half a sheet's thickness); it overlaps the surface by
// delta = r - dist(x).
//
// The surface gives dist, its gradient m (unit: the direction in which the point leaves the
// surface) and its Hessian H. Then, with F_n the Kelvin–Voigt force (kelvin_voigt.hpp),
//   force on the point   F_n m + f_friction,
//   -d force / d x       dF_n/ddelta m m^T + dF_n/drate m (H v)^T - F_n H - d f_friction/dx,
// since d delta/dx = -m and the rate d delta/dt = -m . v. The elastic part derives from the
// energy (2/5) k delta^(5/2). Friction acts between the point and the surface point it touches,
// which is fixed in space (a rigid wall does not slide): its relative position is x itself, and
// its normal, normal force and k_t are lagged at the step's beginning (friction.hpp).
#include <vector>

#include <Eigen/Core>

#include "contact_law/friction.hpp"
#include "contact_law/hertz.hpp"
#include "contact_law/kelvin_voigt.hpp"
#include "contact_law/section_slip.hpp"

namespace tendril::contact_law {

struct SurfaceDistance {
  double distance = 0;
  Vec3 normal = Vec3::Zero();   // d dist / dx, unit
  Mat3 hessian = Mat3::Zero();  // d2 dist / dx2
};

struct PointLaw {
  double k = 0;                 // Hertz constant 4/3 E* sqrt(R*)
  double radius = 0;            // r: contact at dist < r
  Damping damping;
  double effective_mass = 0;    // the point's mass (a rigid surface has an infinite one)
  FrictionCoefficients mu;      // mu_s = 0: no friction
  double shear_modulus = 0;     // G*, for Mindlin's k_t
  double effective_radius = 0;  // R*
};

// R* = r (a sphere of the contact radius on a flat surface), k = 4/3 E* sqrt(r).
PointLaw make_point_law(const Elastic& body, const Elastic& surface, double radius, const Damping& damping,
                        double effective_mass, const FrictionCoefficients& mu);

// Fixed at the step's beginning.
struct PointLag {
  FrictionLag friction;
  bool touching = false;  // overlapping at the step's beginning (else no friction in this step)
};
// v may be null (no velocities: no dashpot).
PointLag begin_point_step(const PointLaw& law, const SurfaceDistance& d, const Vec3* v);
// A lag as plain numbers for checkpoints (normal, F_n, k_t, touching), exact as the histories.
inline constexpr int lag_values = 6;
void append_lag(const PointLag& lag, std::vector<double>& out);
PointLag read_lag(const double* values);  // lag_values numbers

struct PointResult {
  bool active = false;        // overlapping
  double delta = 0;           // r - dist
  double energy = 0;          // elastic (2/5) k delta^(5/2)
  double normal_force = 0;    // F_n >= 0
  double damping_power = 0;   // dissipated by the dashpot (per unit time)
  Vec3 force = Vec3::Zero();  // on the point: normal and friction
  Mat3 stiffness = Mat3::Zero();  // -d force / d x
  FrictionResult friction;    // trial history, slip, dissipated energy of this update
  bool friction_evaluated = false;
  // With a rotating section (a beam node): friction acts at its surface point x + arm m
  // (section_slip.hpp, arm = -r, m the lagged normal turned with the section), with the moment
  // on the node's rotation and the blocks of its tangent (all zero without).
  bool rotates = false;
  Vec3 slip_point = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  Mat3 K_xe = Mat3::Zero(), K_ex = Mat3::Zero(), K_ee = Mat3::Zero();
};

// history: the contact's friction history at the step's beginning (anchored at the slip point:
// x, or x + arm m for a rotating section). section may be null (no rotation).
PointResult evaluate_point(const PointLaw& law, const PointLag& lag, const FrictionHistory& history, const Vec3& x,
                           const SurfaceDistance& d, const Vec3* v, const SectionPoint* section = nullptr);

}  // namespace tendril::contact_law
