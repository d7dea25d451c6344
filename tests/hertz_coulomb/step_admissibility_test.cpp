// The per-pair step rule (step_admissibility.hpp) on two crossed segments of radius r, one at
// height z above the other: overlap delta = 2r - z, so every verdict below follows from z.
#include <gtest/gtest.h>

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
