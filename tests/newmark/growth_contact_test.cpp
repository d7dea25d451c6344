// The growth run of the default scene's ring in a rigid sphere (growth_contact.hpp), dynamic
// against static: the newmark integrator with its default settings (generalized-alpha,
// rho_infinity 0.9), rho = 1 g/cm^3 and a damping ratio of 0.1, must reach the first
// self-contact at the static path's l* (to 1e-3: growth at lambda = 2/s is quasi-static for
// this ring, whose lowest frequency is ~1e4 rad/s) in at most 2000 steps; with constant
// average acceleration the same run took about 65,000. newton: reuse must follow the same
// path within the integrator's tolerance with fewer factorizations, and newton: krylov (GMRES
// preconditioned by a kept factorization) with at most 0.3 factorizations per accepted step.
#include <cstdio>

#include <gtest/gtest.h>

#include "growth_contact.hpp"

namespace {

using namespace tendril::growth;

void print(const char* what, const Contact& c) {
  std::printf("%s: l* = %.6f, %d steps, %d rejected, %d Newton iterations, %d factorizations (%.3f per step)\n", what, c.l,
              c.stats.steps, c.stats.rejected_steps, c.stats.newton_iterations, c.stats.factorizations,
              double(c.stats.factorizations) / c.stats.steps);
}

TEST(GrowthToContact, DynamicRunReachesTheStaticFirstContactInFewSteps) {
  const Contact statics = first_contact(kStatic);
  ASSERT_GT(statics.l, 2.0) << "the static path must reach first contact (l* ~ 2.08 at sigma = 20)";
  const Contact full = first_contact(newmark());
  print("static", statics);
  print("newmark", full);
  ASSERT_GT(full.l, 0.0) << "no self-contact before t_end";
  EXPECT_NEAR(full.l, statics.l, 1e-3);
  EXPECT_LE(full.stats.steps, 2000);

  const Contact reuse = first_contact(newmark("newton: reuse"));
  print("newmark, newton: reuse", reuse);
  EXPECT_NEAR(reuse.l, full.l, 1e-3);
  EXPECT_LT(2 * reuse.stats.factorizations, full.stats.factorizations);

  const Contact krylov = first_contact(newmark("newton: krylov"));
  print("newmark, newton: krylov", krylov);
  EXPECT_NEAR(krylov.l, full.l, 1e-3);
  EXPECT_LE(krylov.stats.factorizations, 0.3 * krylov.stats.steps);
}

}  // namespace
