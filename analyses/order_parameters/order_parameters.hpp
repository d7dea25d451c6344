#pragma once
// The paper's order parameters as plain functions of a filament's centreline (and, for the
// torsion, its nodal triads). Definitions, choices and the closed-form values the tests use:
// docs/order-parameters.md.
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace tendril::order {

using Point = std::array<double, 3>;

// Centroid and principal axes of a polyline taken as a wire of uniform line density: axes
// sorted by descending second moment (variance) of the points about the centroid, as rows of a
// proper rotation (axes[2] = axes[0] x axes[1]).
struct PrincipalFrame {
  Point centroid{};
  std::array<Point, 3> axes{};
  std::array<double, 3> variances{};
};
PrincipalFrame principal_frame(const std::vector<Point>& points, bool closed);

double polyline_length(const std::vector<Point>& points, bool closed);
// `n` points at equal arclength along the polyline (closed: the last point is not repeated).
std::vector<Point> resample(const std::vector<Point>& points, bool closed, int n);

// Turning disorder D = 1 - max_q c(q) of a closed curve (paper, Fig. 4a): tau(s) from the
// first and second derivatives of the projection onto the two axes of largest spread, seen
// along the axis of least spread; c(q) the circular convolution of sgn tau with the halves.
struct TurningDisorder {
  double D = 1;
  double best_cut = 0;        // q / L where c(q) is largest
  double turning_left = 0;    // fraction of the length with tau > 0
};
TurningDisorder turning_disorder(const std::vector<Point>& points, int samples = 0);

// Chirality 1 - S (Meyer & Richards 1991 shape similarity of the tube of radius `radius`
// around the centreline and its mirror image, S = N_AB / sqrt(N_A N_B), maximised over mirror
// planes and rotations about the common centroid). `resolution` = grid cells per tube radius.
struct Chirality {
  double value = 0;                 // 1 - S
  std::array<double, 9> mirror{};   // the improper orthogonal map that matched best (row-major)
  long long cells = 0;              // N_A in grid cells
  int evaluations = 0;
};
Chirality chirality(const std::vector<Point>& points, bool closed, double radius, int resolution = 4);

// Winding number of a closed curve about the axis of least spread through its centroid (the
// number of strands a half-plane bounded by that axis cuts for a bundle), signed.
double winding_number(const std::vector<Point>& points);
// Strands crossing the half-plane bounded by the least-spread axis, at angle `angle` about it.
int strand_crossings(const std::vector<Point>& points, double angle = 0);

// Self-contact of a closed centreline: pairs of points within `contact_distance` that lie at
// least `min_arc` apart along the curve, grouped into contacts (clusters of neighbouring pairs).
// Loops (paper, after Stoop et al. 2008): arcs that start and end at one contact and contain
// no other contact.
struct SelfContact {
  int contacts = 0;
  int loops = 0;
};
SelfContact self_contact(const std::vector<Point>& points, double contact_distance, double min_arc);
inline int loop_count(const std::vector<Point>& points, double contact_distance, double min_arc) {
  return self_contact(points, contact_distance, min_arc).loops;
}

// The smallest distance between segments of a closed centreline that lie more than an eighth of
// its length apart along it (from their nearest ends): first self-contact when it reaches 2r.
double far_distance(const std::vector<Point>& points);
// The same, with the runs of consecutive segments it prunes by (32 above) of the given length:
// the result does not depend on it.
double far_distance(const std::vector<Point>& points, int segments_per_box);

// Coil inclination theta of the spiral (paper, Supplementary Note 2, eq. 2's relation
// l = (R_f/r) sin theta + pi/2 - theta): the angular half-width of the equatorial band the coil
// covers. Axis: least spread of the tangents (retaken from the coil's alone); coil: nodes below
// latitude pi/4 whose tangent is within max_tilt of their latitude circle; theta =
// sqrt(3 <lat^2> + (r/R)^2) over the coil's length, exact for touching rows of tube radius r on
// the sphere of mean radius R. NaN without a radius.
struct CoilInclination {
  double theta = NAN;          // rad
  double coil_fraction = 0;    // the coil's share of the length
  Point axis{};
};
CoilInclination coil_inclination(const std::vector<Point>& points, double radius, double max_tilt = 0.349065850398865915);

// Torsional order <theta_3^2> L^2 = L int theta_3^2 ds of a chain of nodes with triads
// (unit quaternions w, x, y, z, director d1 = tangent), relative to reference triads: per
// segment theta_3 = (twist angle of q_a^-1 q_b - that of Q_a^-1 Q_b) / length, the twist
// angle being the d1 component of the relative rotation vector. For a uniform section this is
// 2 L U_t / (G J).
double torsional_order(const std::vector<Point>& points, const std::vector<std::array<double, 4>>& q,
                       const std::vector<std::array<double, 4>>& Q, bool closed);

// Phase from the order parameters (thresholds documented in docs/order-parameters.md).
struct PhaseThresholds {
  double disorder = 0.2;        // D below: spiral-like order
  double chirality = 0.05;      // 1 - S above: chiral (spiral)
  double torsion = 10.0;        // <theta_3^2> L^2 above: warped
  double contact_fraction = 0;  // Omega_c / Omega above: warped (when known)
};
struct PhaseInput {
  double D = 1, chirality = 0, torsion = 0, winding = 1;
  double contact_fraction = -1;  // < 0: not known
  int contacts = -1;             // self-contacts of the filament; 0: before first contact; < 0: not known
  int strands = -1;              // strands through a half-plane (strand_crossings); < 0: not known
};
struct Phase {
  std::string name;    // spiral, classical, folded, warped, mixed
  std::string reason;  // the comparisons that decided
};
Phase classify(const PhaseInput& in, const PhaseThresholds& t = {});

}  // namespace tendril::order
