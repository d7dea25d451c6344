// The phase classifier on order parameters typical of each phase (docs/order-parameters.md).
#include <gtest/gtest.h>

#include "shapes.hpp"

namespace order = tendril::order;

namespace {
std::string phase(double D, double chi, double torsion, double winding, int contacts = 4) {
  order::PhaseInput in;
  in.contacts = contacts;
  in.D = D, in.chirality = chi, in.torsion = torsion, in.winding = winding;
  return order::classify(in).name;
}
}  // namespace

TEST(Phase, EachPhaseFromItsOrderParameters) {
  EXPECT_EQ(phase(0.02, 0.3, 0.1, 0.0), "spiral");     // ordered halves, chiral, untwisted, windings cancel
  EXPECT_EQ(phase(0.7, 0.2, 0.5, 0.2), "classical");   // disordered turning, no bundle
  EXPECT_EQ(phase(1.0, 0.01, 0.5, 3.0), "folded");     // bundle of three, achiral, untwisted
  EXPECT_EQ(phase(0.8, 0.2, 40.0, 1.0), "warped");     // strongly twisted
  EXPECT_EQ(phase(1.0, 0.0, 0.0, 1.0, 0), "ring");     // before first contact
  EXPECT_EQ(phase(0.4, 0.0, 50.0, 0.0, 0), "ring");    // whatever the other values say
  EXPECT_EQ(phase(0.05, 0.01, 0.0, 0.0), "mixed");     // ordered but achiral and no bundle
}

TEST(Phase, ThresholdsDecideAndAreReported) {
  order::PhaseInput in;
  in.D = 0.1, in.chirality = 0.3, in.torsion = 5.0, in.winding = 0.0;
  order::PhaseThresholds t;
  EXPECT_EQ(order::classify(in, t).name, "spiral");
  t.torsion = 4.0;
  const auto p = order::classify(in, t);
  EXPECT_EQ(p.name, "warped");
  EXPECT_NE(p.reason.find("torsion 5 > 4"), std::string::npos) << p.reason;
  in.contact_fraction = 0.1;
  t.torsion = 100;
  EXPECT_EQ(order::classify(in, t).name, "warped");  // sheet self-contact alone decides
}

namespace {
order::Phase classify_shape(const std::vector<order::Point>& c, double r) {
  order::PhaseInput in;
  in.D = order::turning_disorder(c).D;
  in.chirality = order::chirality(c, true, r, 4).value;
  in.winding = order::winding_number(c);
  in.torsion = 0;
  in.contacts = order::self_contact(c, 2.1 * r, 2 * shapes::kPi * r).contacts;
  return order::classify(in);
}
}  // namespace

TEST(Phase, ShapesOfThePhases) {
  // The spiral of eq. 2: halves turning opposite ways (D = 0), chiral, touching at the poles.
  const auto spiral = classify_shape(shapes::sphere_spiral(4000, 6, 0.6, 0.15), 0.04);
  EXPECT_EQ(spiral.name, "spiral") << spiral.reason;
  // A planar bundle wound three times: achiral, n = 3, strands crossing.
  const auto folded = classify_shape(shapes::wound_ring(1200, 3, 0.05, 0.0), 0.02);
  EXPECT_EQ(folded.name, "folded") << folded.reason;
  // The saddle before its lobes meet.
  const auto ring = classify_shape(shapes::saddle(600, 0.9), 0.05);
  EXPECT_EQ(ring.name, "ring") << ring.reason;
}

TEST(Phase, AChiralBundleIsFoldedWhenItsWindingIsWholeAndMatchesItsStrands) {
  // Three strands twisting about each other like a rope (a bundle in a sheet of gamma = 400):
  // chiral, winding 3 and three strands through a half-plane.
  order::PhaseInput in;
  in.contacts = 6, in.D = 1.0, in.chirality = 0.4, in.torsion = 0.5, in.winding = -3.0, in.strands = 3;
  const auto rope = order::classify(in);
  EXPECT_EQ(rope.name, "folded");
  EXPECT_NE(rope.reason.find("chiral bundle"), std::string::npos) << rope.reason;
  // Between folds the winding takes fractional values (2.12 with 0 strands, 3.53 with 2, seen in
  // a sheet run): a chiral, ordered ring there is still a spiral, not a bundle.
  in.D = 0.05, in.winding = 2.1203, in.strands = 0;
  EXPECT_EQ(order::classify(in).name, "spiral");
  in.winding = 3.5339, in.strands = 2;
  EXPECT_EQ(order::classify(in).name, "spiral");
  // A whole winding whose strands differ (or are not known) is not taken for a chiral bundle.
  in.D = 1.0, in.winding = 3.0, in.strands = 2;
  EXPECT_EQ(order::classify(in).name, "mixed");
  in.strands = -1;
  EXPECT_EQ(order::classify(in).name, "mixed");
}

TEST(Phase, AThreeStrandRopeShapeIsFolded) {
  // The (3, 1) torus curve with a round cross-section: chiral, n = 3.
  const auto c = shapes::wound_ring(1200, 3, 0.02, 1.0);  // strands 0.035 apart, touching at r = 0.02
  order::PhaseInput in;
  in.D = order::turning_disorder(c).D;
  in.chirality = order::chirality(c, true, 0.02, 4).value;
  in.winding = order::winding_number(c);
  in.strands = order::strand_crossings(c);
  in.contacts = order::self_contact(c, 2.1 * 0.02, 2 * shapes::kPi * 0.02).contacts;
  ASSERT_GT(in.chirality, order::PhaseThresholds{}.chirality);
  const auto p = order::classify(in);
  EXPECT_EQ(p.name, "folded") << p.reason;
}
