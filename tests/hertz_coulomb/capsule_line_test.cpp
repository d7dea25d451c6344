// The capsule–sheet line contact (capsule_line.hpp): a chain of Hertz spheres of radius r, one
// per radius of the capsule's length, sampled ends included. Checked against its closed forms:
// a capsule lying flat carries (L/r) k delta^(3/2), a capsule standing on its end carries its
// end sample's share, and the load moves continuously between the ends as the capsule tilts
// through parallel (where the single-point law jumped from one end to the other).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "capsule_line.hpp"
#include "load_continuity.hpp"
#include "pair_contact.hpp"

namespace hc = tendril::hertz_coulomb;
using hc::PairType;
using hc::Vec3;

namespace {

constexpr double r = 0.5e-3, h = 0.5e-3;
const hc::Elastic filament{1e9, 1.0 / 3.0}, sheet{1e5, 1.0 / 3.0};

hc::PairLaw law() {
  return hc::make_pair_law(PairType::capsule_sheet, filament, sheet, r, h, hc::no_damping(), 1.0, {});
}

// A large triangle in z = 0 and a capsule whose ends are at heights z0 and z1.
std::vector<Vec3> capsule_over_sheet(double L, double z0, double z1) {
  const double S = 100 * r;
  return {{2 * r, 3 * r, z0}, {2 * r + L, 3 * r, z1}, {-S, -S, 0}, {S, -S, 0}, {0, S, 0}};
}

hc::PairResult evaluate(const std::vector<Vec3>& x) {
  const hc::PairLaw pl = law();
  const hc::PairLag lag = hc::begin_pair_step(PairType::capsule_sheet, pl, x.data(), nullptr);
  return hc::evaluate_pair(PairType::capsule_sheet, pl, lag, {}, x.data(), nullptr);
}

}  // namespace

TEST(CapsuleLine, SamplesAtMostTheRadiusApartEndsIncluded) {
  EXPECT_EQ(hc::capsule_sampling(0.3 * r, r).pieces, 2);   // at least two pieces
  EXPECT_EQ(hc::capsule_sampling(2.5 * r, r).pieces, 3);
  EXPECT_EQ(hc::capsule_sampling(100 * r, r).pieces, hc::max_capsule_pieces);
  const hc::CapsuleSampling s = hc::capsule_sampling(2.5 * r, r);
  double sum = 0;
  for (int q = 0; q < s.samples(); ++q) sum += s.weight(q);
  EXPECT_NEAR(sum, 2.5, 1e-14);  // L / r
  EXPECT_DOUBLE_EQ(s.weight(0), 0.5 * s.weight(1));
  EXPECT_DOUBLE_EQ(s.parameter(s.samples() - 1), 1.0);
}

TEST(CapsuleLine, AFlatCapsuleCarriesOneHertzSpherePerRadiusOfLength) {
  const hc::PairLaw pl = law();
  // k = 4/3 E* sqrt(r) with 1/E* = (1 - nu^2)(1/E_f + 1/E_s).
  const double k = 4.0 / 3.0 / ((8.0 / 9.0) * (1 / 1e9 + 1 / 1e5)) * std::sqrt(r);
  ASSERT_NEAR(pl.k, k, 1e-12 * k);
  for (double L : {0.7 * r, 2.5 * r, 40 * r})
    for (double delta : {1e-3 * r, 3e-2 * r}) {
      const double z = r + h / 2 - delta;
      const hc::PairResult res = evaluate(capsule_over_sheet(L, z, z));
      ASSERT_TRUE(res.active);
      const double F = (L / r) * k * std::pow(delta, 1.5);
      const Vec3 f0 = res.force.segment<3>(0), f1 = res.force.segment<3>(3);
      EXPECT_NEAR(f0.z() + f1.z(), F, 1e-10 * F) << L / r;
      EXPECT_NEAR(f0.z(), f1.z(), 1e-10 * F);  // symmetric: each end node half
      EXPECT_NEAR(res.normal_force, F, 1e-10 * F);
      EXPECT_NEAR(res.energy, (L / r) * 0.4 * k * std::pow(delta, 2.5), 1e-10 * res.energy);
      EXPECT_NEAR(-res.delta, -delta, 1e-12 * r);
    }
}

TEST(CapsuleLine, ACapsuleOnItsEndCarriesItsEndSamplesShare) {
  const double L = 4 * r, delta = 0.02 * r, z = r + h / 2 - delta;
  const hc::PairLaw pl = law();
  // Standing steeply: only the end sample touches.
  const std::vector<Vec3> x = {{2 * r, 3 * r, z}, {2 * r + 0.1 * r, 3 * r, z + L}, {-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  const hc::PairResult res = evaluate(x);
  const hc::CapsuleSampling s = hc::capsule_sampling((x[1] - x[0]).norm(), r);
  EXPECT_NEAR(res.normal_force, s.weight(0) * pl.k * std::pow(delta, 1.5), 1e-10 * res.normal_force);
}

TEST(CapsuleLine, TheLoadMovesContinuouslyBetweenTheEndsThroughParallel) {
  // Tilt t: the ends' heights z -/+ t L/2. The end node's force at +t and -t differ by O(t): the
  // difference halves with t (a jump would not shrink).
  const double L = 3 * r, z = r + h / 2 - 0.02 * r;
  auto end_force = [&](double t) { return evaluate(capsule_over_sheet(L, z - t * L / 2, z + t * L / 2)).force(2); };
  const double F = end_force(0);
  hc_test::expect_end_force_continuous_through_parallel(end_force, F);
}
