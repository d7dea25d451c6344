#pragma once
// Coulomb stick–slip friction at one contact point, with a stick anchor (Wriggers,
// Computational Contact Mechanics, 2006, ch. 5: penalty regularisation, return mapping).
//
// x is the relative position p_a - p_b of the contact's two body points; the anchor is the
// value of x at which the tangential spring is unstretched. The elastic slip is
// u = P (x - anchor), P = I - n n^T the projection on the tangent plane, and
//   trial force  f = -k_t u;
//   stick while |f| <= mu F_n, with mu = mu_s from stick and mu_d while sliding;
//   otherwise slip: f = -mu_d F_n u/|u|, and the anchor moves (return mapping) so that
//   |k_t u| = mu_d F_n; the energy dissipated is mu_d F_n times the anchor's travel.
// The force acts on body a; body b receives -f.
//
// Two tangents. Lagged (the default): n, F_n and k_t are fixed at the step's beginning, so f
// derives from a potential in x (1/2 k_t |u|^2 in stick, mu_d F_n |u| in slip) and its tangent
// df/dx is symmetric. Exact: n = x/|x| and F_n = F_n(|x|) follow the current state; the tangent is
// then not symmetric.
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace tendril::contact_law {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct FrictionCoefficients {
  double mu_s = 0;
  double mu_d = 0;
  // A contact that slips in one iteration of a step is sliding for the rest of that step: its
  // limit is then mu_d F_n, at which stick and slip give the same force. Without the latch the
  // static limit mu_s F_n meets the lower sliding force mu_d F_n at a jump, and Newton cycles
  // between stick and slip there (README, "Friction"). The users apply it (slip_latched).
  bool latch_slip = true;
  static FrictionCoefficients from_static(double mu_s, double ratio = 0.9) { return {mu_s, ratio * mu_s}; }
};

// What a contact remembers between steps (committed on accept, restored on reject).
struct FrictionHistory {
  Vec3 anchor = Vec3::Zero();
  bool sliding = false;  // slipped in the last accepted step: mu_d applies
};

// The step's history after an evaluation whose update slipped: sliding from then on (the
// anchor stays the step's), when the coefficients latch; otherwise the history as it was.
inline FrictionHistory slip_latched(const FrictionCoefficients& mu, const FrictionHistory& h, bool slipped) {
  FrictionHistory out = h;
  if (mu.latch_slip && slipped) out.sliding = true;
  return out;
}

// A new contact starts stuck at its current relative position.
inline FrictionHistory new_contact(const Vec3& x) { return {x, false}; }

// A history as plain numbers for checkpoints: anchor x y z, sliding (0 or 1). Exact: the
// doubles are stored as they are, so a resumed run continues to the bit.
inline constexpr int history_values = 4;
void append_history(const FrictionHistory& h, std::vector<double>& out);
FrictionHistory read_history(const double* values);  // history_values numbers
// The count stored at h[at] of items of per_item numbers that follow it: checked to be a whole
// number >= 0 whose items fit in h, else an Error naming `who` (a hand-edited or cut checkpoint).
std::size_t history_count(const std::vector<double>& h, std::size_t at, std::size_t per_item, const char* who);
// A counter of work (evaluations, searches) as stored: 0 unless a whole number >= 0.
std::uint64_t history_counter(double value);

// Fixed at the beginning of a step.
struct FrictionLag {
  Vec3 normal = Vec3::UnitZ();
  double normal_force = 0;  // F_n, lagged
  double stiffness = 0;     // k_t
};

struct FrictionResult {
  Vec3 force = Vec3::Zero();     // on body a
  Mat3 tangent = Mat3::Zero();   // d force / d x
  Mat3 tangent_normal = Mat3::Zero();  // d force / d y where the normal follows y (friction_exact with y); else 0
  FrictionHistory next;          // trial history (commit if the step is accepted)
  bool slipping = false;
  double slip = 0;               // anchor travel in this update
  double dissipated = 0;         // mu_d F_n * slip
};

FrictionResult friction_lagged(const FrictionCoefficients& mu, const FrictionLag& lag, const FrictionHistory& old,
                               const Vec3& x);

// Current normal n = x/|x| and normal force F_n(d) with d = |x|, dF_n/dd; k_t stays lagged.
struct NormalOfDistance {
  double force = 0;
  double d_distance = 0;  // dF_n / d|x|
};
FrictionResult friction_exact(const FrictionCoefficients& mu, double stiffness, const FrictionHistory& old,
                              const Vec3& x, const std::function<NormalOfDistance(double)>& normal_force);
// The same where the slip point x and the point that sets the normal differ: the relative
// position y of the two centre lines gives n = y/|y| and F_n(|y|), while x (their surface
// points, section_slip.hpp) slips. tangent is d force/dx, tangent_normal d force/dy.
FrictionResult friction_exact(const FrictionCoefficients& mu, double stiffness, const FrictionHistory& old,
                              const Vec3& x, const Vec3& y, const std::function<NormalOfDistance(double)>& normal_force);

// A stuck contact whose contact point moves between steps (the closest points slide along the
// segments, a section rolls): the committed stretch u = x_end - anchor, x_end the slip point
// at the step's end, moves onto the next step's slip point x_begin and its tangent plane with
// its length kept (Luding 2008): anchor' = x_begin - |u| P u / |P u|, P = I - n n^T. The motion
// of the contact point itself is no slip.
FrictionHistory carry_over(const FrictionHistory& committed, const Vec3& x_end, const Vec3& x_begin, const Vec3& normal);

// The stretch as the friction force saw it: the anchor moved along the step's normal so that
// x - anchor lies in its tangent plane (anchor' = x - P (x - anchor)). Committed this way, a
// stretch carries over without the motion normal to the plane in it (a rolling section's surface
// point leaves the plane by r theta^2 / 2 per step, which is no tangential stretch).
FrictionHistory in_plane(const FrictionHistory& h, const Vec3& x, const Vec3& normal);

}  // namespace tendril::contact_law
