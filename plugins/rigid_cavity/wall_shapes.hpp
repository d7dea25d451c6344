#pragma once
// The rigid walls' distance fields: for a point x, the distance to the wall, its gradient (the
// unit normal pointing away from the wall, into the space the bodies may occupy) and its
// Hessian, which is all the point-contact law needs (contact_law/point_contact.hpp).
//
//   sphere (inside):  dist = R - |x - c|,  m = -(x - c)/|x - c|,  H = -(I - m m^T)/|x - c|
//   infinite plane:   dist = n . (x - p),  m = n,  H = 0 (a half-space: a point behind the
//                     plane is pushed back out)
//   finite plate:     a rectangle (centre p, normal n, sides a along u and b along n x u):
//                     dist = |x - c(x)| with c the rectangle's closest point, so its rim is
//                     rounded and the energy is continuous as a point slides off it;
//                     m = (x - c)/dist, H = (I - m m^T)(I - C)/dist, C the projection on the
//                     rectangle's axes along which c is not clamped. Two-sided and thin: a point
//                     exactly on it has no normal and feels nothing.
#include <contact_law/point_contact.hpp>

namespace tendril::cavity {

using contact_law::Mat3;
using contact_law::SurfaceDistance;
using contact_law::Vec3;

struct SphereWall {
  Vec3 center = Vec3::Zero();
};
// false at the centre (no normal).
bool distance(const SphereWall& w, double R, const Vec3& x, SurfaceDistance& d);

struct PlaneWall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitY();  // unit, in the plane, v = n x u
  bool finite = false;
  double half_u = 0, half_v = 0;  // half the side lengths (finite only)
};
// The plane through `point` with `normal` (normalised here); finite when sides are given (> 0),
// the first side along `axis` projected on the plane (any in-plane direction if axis is zero).
PlaneWall make_plane(const Vec3& point, const Vec3& normal, double side_u = 0, double side_v = 0,
                     const Vec3& axis = Vec3::Zero());
// false where there is no normal (on a finite plate).
bool distance(const PlaneWall& w, const Vec3& x, SurfaceDistance& d);

}  // namespace tendril::cavity
