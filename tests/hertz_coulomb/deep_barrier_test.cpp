// The deep-contact barrier (deep_barrier.hpp) against its definition: force and stiffness are
// the derivatives of its energy, it starts C2 at d_hat (adds nothing at shallow overlaps), its
// force half way to the middle surface is `strength` times Hertz's there, it grows without
// bound as the centre line nears the other middle surface, and the Kelvin–Voigt force takes it
// as part of its spring.
#include <cmath>

#include <gtest/gtest.h>

#include "deep_barrier.hpp"
#include "kelvin_voigt.hpp"

namespace hc = tendril::hertz_coulomb;

namespace {
// The paper's filament on its sheet: r = h = 0.5 mm, offset r + h/2, k of a plausible pair.
constexpr double r = 0.5e-3, h = 0.5e-3, offset = r + 0.5 * h, k = 1.0e5;
const hc::DeepBarrier barrier = hc::make_deep_barrier(offset, std::min(r, h), 0.5, 1.0);
// Start delta_0 = 0.5 min(r, h); reach d_hat = offset - delta_0.
constexpr double delta0 = 0.25e-3, d_hat = offset - delta0;
}  // namespace

TEST(DeepBarrier, ForceAndStiffnessAreTheDerivativesOfItsEnergy) {
  for (double f : {0.02, 0.1, 0.3, 0.5, 0.8, 0.97}) {
    const double delta = offset - f * d_hat, e = 1e-9 * d_hat;
    const auto at = [&](double x) { return hc::deep_barrier(barrier, k, offset, x); };
    const double force = (at(delta + e).energy - at(delta - e).energy) / (2 * e);
    const double stiffness = (at(delta + e).force - at(delta - e).force) / (2 * e);
    EXPECT_NEAR(at(delta).force, force, 1e-6 * std::abs(force) + 1e-12) << f;
    EXPECT_NEAR(at(delta).stiffness, stiffness, 1e-5 * std::abs(stiffness) + 1e-6) << f;
    EXPECT_GT(at(delta).force, 0.0) << "repulsive";
    EXPECT_GT(at(delta).stiffness, 0.0) << "stiffening";
  }
}

TEST(DeepBarrier, StartsTwiceDifferentiablyAtItsReachAndIsZeroBeyond) {
  for (double delta : {-1e-4, 0.0, 0.1e-3, delta0}) {
    const hc::HertzResponse b = hc::deep_barrier(barrier, k, offset, delta);
    EXPECT_EQ(b.energy, 0.0);
    EXPECT_EQ(b.force, 0.0);
    EXPECT_EQ(b.stiffness, 0.0);
  }
  // Just inside, s = (d_hat - d) / d_hat: energy c k d_hat^2 s^3, force 3 c k d_hat s^2, stiffness 6 c k s.
  const double s = 1e-4;
  const hc::HertzResponse b = hc::deep_barrier(barrier, k, offset, delta0 + s * d_hat);
  const double scale = barrier.scale * k;
  EXPECT_NEAR(b.energy / (scale * d_hat * d_hat * s * s * s), 1.0, 1e-3);
  EXPECT_NEAR(b.force / (scale * d_hat * 3 * s * s), 1.0, 1e-3);
  EXPECT_NEAR(b.stiffness / (scale * 6 * s), 1.0, 1e-3);
}

TEST(DeepBarrier, HalfWayItsForceIsStrengthTimesHertzsAndItGrowsWithoutBound) {
  const double half = delta0 + 0.5 * d_hat;
  const double hertz_half = k * half * std::sqrt(half);
  for (double strength : {0.5, 1.0, 4.0}) {
    const hc::DeepBarrier b = hc::make_deep_barrier(offset, std::min(r, h), 0.5, strength);
    EXPECT_NEAR(hc::deep_barrier(b, k, offset, half).force, strength * hertz_half, 1e-12 * hertz_half) << strength;
  }
  // At d = 1e-6 d_hat the force is ~ c k d_hat^2 / d: beyond any load Hertz would hold there.
  const double hertz_at_offset = k * offset * std::sqrt(offset);
  EXPECT_GT(hc::deep_barrier(barrier, k, offset, offset - 1e-6 * d_hat).force, 1e5 * hertz_at_offset);
  // Strength 0: no barrier at all.
  EXPECT_EQ(hc::make_deep_barrier(offset, std::min(r, h), 0.5, 0.0).reach, 0.0);
}

TEST(DeepBarrier, ProportionalToTheHertzConstantSoSamplesAtOneDepthAdd) {
  const double delta = offset - 0.2 * d_hat;
  const auto a = hc::deep_barrier(barrier, 3.0, offset, delta), b = hc::deep_barrier(barrier, 5.0, offset, delta);
  const auto sum = hc::deep_barrier(barrier, 8.0, offset, delta);
  EXPECT_NEAR(a.force + b.force, sum.force, 1e-14 * sum.force);
  EXPECT_NEAR(a.stiffness + b.stiffness, sum.stiffness, 1e-14 * sum.stiffness);
}

TEST(DeepBarrier, KelvinVoigtTakesItIntoItsSpring) {
  const double delta = offset - 0.3 * d_hat, rate = 2e-3, m = 1e-4;
  const hc::Damping damping = hc::damping_restitution(0.5);
  const hc::HertzResponse b = hc::deep_barrier(barrier, k, offset, delta);
  const auto with = [&](double x, double v) {
    return hc::kelvin_voigt(k, damping, x, v, m, hc::deep_barrier(barrier, k, offset, x));
  };
  const hc::NormalForce plain = hc::kelvin_voigt(k, damping, delta, rate, m), f = with(delta, rate);
  EXPECT_NEAR(f.elastic, plain.elastic + b.force, 1e-12 * f.elastic);
  EXPECT_NEAR(f.force, plain.force + b.force, 1e-12 * f.force);
  EXPECT_EQ(f.d_rate, plain.d_rate);  // the dashpot stays Hertz's
  const double e = 1e-9 * d_hat;
  EXPECT_NEAR(f.d_delta, (with(delta + e, rate).force - with(delta - e, rate).force) / (2 * e), 1e-5 * f.d_delta);
}
