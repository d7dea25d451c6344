#pragma once
// One contact pair from vertex positions to vertex forces: the narrow phase, the Hertz spring
// with its Kelvin–Voigt dashpot along the normal, and Coulomb friction at the pair's material
// points. This is what the interaction evaluates per active candidate; the plugin only maps
// vertices to body points (weights over nodes) and back.
//
// Vertex order: capsule–capsule a0 a1 b0 b1; capsule–sheet a0 a1 t0 t1 t2; sheet–sheet
// a0 a1 a2 b0 b1 b2 (as the narrow-phase queries).
//
// Friction acts between the two material points that were closest at the step's beginning
// (their weights are lagged with the normal, the normal force and k_t), so sliding within a
// step stretches the stick spring; between steps the spring's stretch carries over to the new
// closest points (carry_over), so stick survives the contact point moving along a segment.
// On beams (vertices with rotations) the material points are those of the sections' surfaces
// that touch, x_k + rho_k dR_k n0 (contact_law/section_slip.hpp): a rolling filament does not
// slip, and the friction force exerts its moment on the sections' rotations.
#include <array>

#include <Eigen/Core>

#include "capsule_line.hpp"
#include "capsule_pair.hpp"
#include "closest_pair.hpp"
#include "deep_barrier.hpp"
#include "friction.hpp"
#include "hertz.hpp"
#include "kelvin_voigt.hpp"

#include <contact_law/section_slip.hpp>

namespace tendril::hertz_coulomb {

int pair_vertices(PairType type);
ClosestPair closest(PairType type, const Vec3* x);

struct PairLaw {
  double k = 0;               // Hertz constant 4/3 E* sqrt(R*)
  double offset = 0;          // r_a + r_b, r + h/2 or (h_a + h_b)/2: contact at distance < offset
  Damping damping;            // Kelvin–Voigt dashpot
  double effective_mass = 0;  // m*, for the restitution form of the dashpot
  FrictionCoefficients mu;    // mu_s = 0: no friction
  double shear_modulus = 0;   // G*, for Mindlin's k_t
  double effective_radius = 0;  // R*
  double size_a = 0, size_b = 0;  // r or h of each side (capsule–capsule samples: capsule_pair.hpp)
  DeepBarrier barrier;            // beyond Hertz's reach (deep_barrier.hpp); none by default
};

// The elastic normal law of one contact of constant k at overlap delta: Hertz plus the deep
// barrier; and with the pair's Kelvin–Voigt dashpot at overlap rate `rate`.
HertzResponse elastic_normal(const PairLaw& law, double k, double delta);
NormalForce normal_force(const PairLaw& law, double k, double delta, double rate);

PairLaw make_pair_law(PairType type, const Elastic& a, const Elastic& b, double size_a, double size_b,
                      const Damping& damping, double effective_mass, const FrictionCoefficients& mu);

// Fixed at the step's beginning.
struct PairLag {
  std::array<double, max_pair_vertices> weights{};  // material points: x_rel = sum_k w_k x_k
  FrictionLag friction;
  bool touching = false;  // overlapping at the step's beginning (else no friction in this step)
  // Capsule–sheet pairs: the capsule's samples (capsule_line.hpp). Friction acts at the samples'
  // load centre: weights, normal and normal force are the samples' force-weighted means and sums.
  // Capsule–capsule pairs: both capsules' samples, and the blend at the step's beginning
  // (capsule_pair.hpp); friction acts at the load centre of the blended point and line laws.
  // Sheet–sheet pairs: both triangles' fixed quadrature points (sheet_pair.hpp, nothing to keep);
  // friction acts at their load centre as for the capsule's samples.
  CapsuleSampling sampling, sampling_b;
  double line_stiffness = 0;  // sum of the touching samples' Hertz constants (the exact friction form's F_n(d))
};

// v: vertex velocities (may be null: no damping contribution). known: closest(type, x) when the
// caller has it already (may be null; capsule–sheet and sheet–sheet pairs use their samples
// instead).
PairLag begin_pair_step(PairType type, const PairLaw& law, const Vec3* x, const Vec3* v,
                        const ClosestPair* known = nullptr);

// carry_over (contact_law/friction.hpp) moves the spring's committed stretch onto the new
// step's slip point and normal, with its length kept.
using contact_law::SectionPoint;
using Sections = std::array<SectionPoint, max_pair_vertices>;

// The centre lines' (middle surfaces') relative position at the lagged weights, sum_k w_k x_k.
Vec3 relative_position(const PairLag& lag, const Vec3* x, int vertices);
// The vertices' sections: rotates[k] for a vertex with rotations (a beam node), m[k] its lagged
// normal turned with the section; arm_k = w_k rho_k with rho = -radius_a on a (a capsule's
// radius; 0 for a sheet) and +radius_b on b.
Sections pair_sections(PairType type, const PairLag& lag, double radius_a, double radius_b, const bool* rotates,
                       const Vec3* m);
// The slip point: relative_position plus the sections' surface offsets (sections may be null).
Vec3 slip_position(const PairLag& lag, const Vec3* x, int vertices, const SectionPoint* sections);

struct PairResult {
  bool active = false;
  double delta = 0;           // overlap
  double energy = 0;          // elastic (2/5) k delta^(5/2)
  double normal_force = 0;    // F_n >= 0
  Vec3 point = Vec3::Zero();  // contact point on a (closest point of its centre line or middle surface)
  Vec3 normal = Vec3::Zero(); // unit, from b towards a
  double damping_power = 0;   // dissipated by the dashpot (per unit time)
  Eigen::VectorXd force;      // on the vertices (3 n): normal and friction
  Eigen::MatrixXd stiffness;  // -d force / d x
  Eigen::MatrixXd damping;    // -d force / d v
  FrictionResult friction;    // trial history, slip, dissipated energy of this update
  bool friction_evaluated = false;
  // With sections: the friction moments on the vertices' rotations (3 n) and the tangent's
  // blocks that involve them (contact_law/section_slip.hpp; empty without sections).
  bool rotations = false;
  Eigen::VectorXd moment;
  Eigen::MatrixXd K_xe, K_ex, K_ee;
};

// Friction's tangent. lagged (the default): n, F_n, k_t fixed at the step's beginning, a
// symmetric tangent. exact: the friction force follows the current normal and normal force of
// the material points, n = x_rel/|x_rel| and F_n = k (offset - |x_rel|)^(3/2) (the elastic
// part), and its tangent is the exact, non-symmetric derivative of that force.
enum class FrictionTangent { lagged, exact };

// history: the friction history of this contact at the step's beginning (after carry_over).
// sections: the vertices' sections (pair_sections; null: friction at the centre lines'/middle
// surfaces' points, the history anchored there).
PairResult evaluate_pair(PairType type, const PairLaw& law, const PairLag& lag, const FrictionHistory& history,
                         const Vec3* x, const Vec3* v, FrictionTangent tangent = FrictionTangent::lagged,
                         const SectionPoint* sections = nullptr);

// A cheap lower bound: false when the boxes of the two primitives' vertices are farther apart
// than the contact offset, so the pair cannot touch and the exact distance is not needed.
bool may_touch(PairType type, const Vec3* x, double offset);
// Whether friction acts on the pair in this step: it touched at the step's beginning (its lag).
inline bool friction_applies(const PairLaw& law, const PairLag& lag) {
  return lag.touching && law.mu.mu_s > 0 && lag.friction.normal_force > 0;
}
// Whether evaluate_pair would find nothing to do (no friction, no sample within reach): it then
// returns an inactive result that adds nothing, so a caller may skip it and its allocations
// (most of a contact search's candidates, at every evaluation).
inline bool pair_idle(PairType type, const PairLaw& law, const PairLag& lag, const Vec3* x) {
  return !friction_applies(law, lag) && !may_touch(type, x, law.offset);
}
double distance_lower_bound(PairType type, const Vec3* x);
// Cheaper than the exact distance, for the far candidates: true only when the two primitives
// are certainly farther apart than reach, their vertices' projections on the line through
// their centroids being separated by more (a lower bound of the distance of convex sets) with a
// margin for rounding; so whenever it is true, closest(type, x).distance > reach as well.
bool certainly_farther(PairType type, const Vec3* x, double reach);

}  // namespace tendril::hertz_coulomb
