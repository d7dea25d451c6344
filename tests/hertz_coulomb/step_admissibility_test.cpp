// The per-pair step rule (step_admissibility.hpp) on two crossed segments of radius r, one at
// height z above the other: overlap delta = 2r - z, so every verdict below follows from z.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "primitive_distance.hpp"
#include "segment_distance.hpp"
#include "step_admissibility.hpp"

namespace {

using tendril::hertz_coulomb::pair_inadmissible;
using tendril::hertz_coulomb::PairType;
using tendril::hertz_coulomb::StepRule;
using tendril::hertz_coulomb::Vec3;

const double r = 0.01;

// Lower segment along x at z = 0, upper along y at height z (shifted by dx along x).
void crossed(double z, Vec3* x, double dx = 0) {
  x[0] = {-1, 0, 0}, x[1] = {1, 0, 0};
  x[2] = {dx, -1, z}, x[3] = {dx, 1, z};
}

std::optional<std::string> verdict(double z0, double z1, StepRule rule = {}) {
  Vec3 a[4], b[4];
  crossed(z0, a);
  crossed(z1, b);
  return pair_inadmissible(PairType::capsule_capsule, a, b, 2 * r, r, rule);
}

TEST(StepAdmissibility, OverlapUpToTheAllowedFractionOfTheRadiusIsAccepted) {
  // Allowed overlap 0.5 r: z down to 1.5 r.
  EXPECT_FALSE(verdict(3 * r, 1.51 * r));
  EXPECT_TRUE(verdict(3 * r, 1.49 * r));
  StepRule loose;
  loose.max_penetration = 0.8;
  EXPECT_FALSE(verdict(3 * r, 1.21 * r, loose));
  EXPECT_TRUE(verdict(3 * r, 1.19 * r, loose));
}

TEST(StepAdmissibility, PassingThroughIsRefusedEvenWhenBothEndsAreFarApart) {
  // From 10 r above to 10 r below: no overlap at either end, a crossing in between.
  const auto why = verdict(10 * r, -10 * r);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("passing through"), std::string::npos) << *why;
  StepRule no_sweep;
  no_sweep.tunnelling = false;
  EXPECT_FALSE(verdict(10 * r, -10 * r, no_sweep));  // what the check prevents
  // The same motion stopped short of contact is fine.
  EXPECT_FALSE(verdict(10 * r, 2.5 * r));
}

TEST(StepAdmissibility, AGlancingPassIsCaughtOnlyWhenItComesTooClose) {
  // The upper segment moves sideways past the end of the lower one (x from -3 to 3): its
  // distance to the lower segment's end point is |z| at x = 1, wherever the ends are.
  for (double z : {1.6 * r, 1.4 * r}) {
    Vec3 a[4], b[4];
    crossed(z, a, 3.0);
    crossed(z, b, -3.0);
    const auto why = pair_inadmissible(PairType::capsule_capsule, a, b, 2 * r, r, StepRule{});
    EXPECT_EQ(bool(why), z < 1.5 * r) << z;
  }
}

TEST(StepAdmissibility, ADeepStartingOverlapMayOpenButNotDeepen) {
  // Start at overlap 1.5 r (z = 0.5 r), far beyond the 0.5 r allowed; a step may deepen it by
  // 0.05 r at most (max_deepening).
  EXPECT_FALSE(verdict(0.5 * r, 0.9 * r));  // pushed apart
  EXPECT_FALSE(verdict(0.5 * r, 0.5 * r));  // held
  EXPECT_TRUE(verdict(0.5 * r, 0.4 * r));   // 0.1 r deeper
  EXPECT_TRUE(verdict(0.5 * r, -0.5 * r));  // through
}

}  // namespace

TEST(StepAdmissibility, BeyondTheAllowedOverlapAStepMayDeepenOnlyByMaxDeepening) {
  // From overlap 0.49 r (z = 1.51 r), just inside the 0.5 r allowed: a step may end at most
  // 0.05 r deeper, at 0.54 r (z = 1.46 r), however the overlap got there.
  EXPECT_FALSE(verdict(1.51 * r, 1.47 * r));  // 0.53 r: a gradual deepening, as a soft contact under load
  EXPECT_TRUE(verdict(1.51 * r, 1.45 * r));   // 0.55 r
  // Step by step, each within 0.05 r, the overlap goes on deeper (no deadlock when the law's
  // equilibrium lies beyond 0.5 r)...
  for (double z = 1.51 * r; z > 1.0 * r; z -= 0.04 * r) EXPECT_FALSE(verdict(z, z - 0.04 * r)) << z / r;
  // ...but a jump from far away to beyond the allowed overlap is refused, both by the end state
  // and by the swept test.
  EXPECT_TRUE(verdict(3 * r, 1.47 * r));
  StepRule strict;
  strict.max_deepening = 0;  // never beyond max_penetration
  EXPECT_TRUE(verdict(1.51 * r, 1.49 * r, strict));
  EXPECT_FALSE(verdict(1.51 * r, 1.50 * r + 1e-12, strict));
}

namespace {

using tendril::hertz_coulomb::pair_out_of_reach;

// The pair's exact distance (primitive_distance: segments and triangles as they are) along the
// linear motion, at fine steps.
double closest_along(PairType type, const Vec3* x0, const Vec3* x1, int n) {
  double best = INFINITY;
  for (int s = 0; s <= 400; ++s) {
    Vec3 x[6];
    for (int k = 0; k < n; ++k) x[k] = x0[k] + (s / 400.0) * (x1[k] - x0[k]);
    const double d = type == PairType::capsule_capsule  ? tendril::hertz_coulomb::segment_segment(x[0], x[1], x[2], x[3]).distance
                     : type == PairType::capsule_sheet ? tendril::hertz_coulomb::segment_triangle(x[0], x[1], x[2], x[3], x[4]).distance
                                                       : tendril::hertz_coulomb::triangle_triangle(x, x + 3).distance;
    best = std::min(best, d);
  }
  return best;
}

}  // namespace

TEST(StepAdmissibility, PairsOutOfReachStayApartAndHaveNothingToRefuse) {
  // Random pairs of every type, random motions: wherever the cheap test says out of reach, the
  // exact distance stays above the contact distance all along the step and the full rule
  // refuses nothing. Near misses (the test saying no while the pair stays apart) must occur
  // too, or the test would not be near its bound.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double offset = 0.2;
  for (PairType type : {PairType::capsule_capsule, PairType::capsule_sheet, PairType::sheet_sheet}) {
    const int n = type == PairType::capsule_capsule ? 4 : type == PairType::capsule_sheet ? 5 : 6;
    const int na = type == PairType::sheet_sheet ? 3 : 2;
    int out = 0, near_miss = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      Vec3 x0[6], x1[6];
      const Vec3 shift(u(rng) * 2.5, u(rng) * 2.5, u(rng) * 2.5), drift(u(rng), u(rng), u(rng));
      const double speed = 0.3 * std::abs(u(rng));
      for (int k = 0; k < n; ++k) {
        x0[k] = 0.5 * Vec3(u(rng), u(rng), u(rng)) + (k >= na ? shift : Vec3::Zero());
        x1[k] = x0[k] + speed * (Vec3(u(rng), u(rng), u(rng)) + (k >= na ? drift : Vec3::Zero()));
      }
      const bool skip = pair_out_of_reach(type, x0, x1, offset);
      const double d = closest_along(type, x0, x1, n);
      if (skip) {
        ++out;
        EXPECT_GT(d, offset) << int(type) << " trial " << trial;
        EXPECT_FALSE(pair_inadmissible(type, x0, x1, offset, 0.1, StepRule{})) << int(type) << " trial " << trial;
      } else if (d > offset && d < offset + 0.3) {
        ++near_miss;
      }
    }
    EXPECT_GT(out, 300) << int(type);
    EXPECT_GT(near_miss, 20) << int(type);
  }
  // Both primitives moving towards each other close the gap by twice the motion: two crossed
  // segments 1.5 motions beyond the contact distance end in contact, and are in reach.
  const double m = 0.1;
  Vec3 a[4], b[4];
  crossed(2 * r + 1.5 * m, a);
  for (int k = 0; k < 4; ++k) b[k] = a[k] + Vec3(0, 0, k < 2 ? m : -m);
  EXPECT_FALSE(pair_out_of_reach(PairType::capsule_capsule, a, b, 2 * r));
  EXPECT_TRUE(verdict(2 * r + 1.5 * m, 2 * r - 0.5 * m)) << "the same motion, seen from the lower segment";
}
