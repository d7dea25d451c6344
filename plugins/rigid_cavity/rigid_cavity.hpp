#pragma once
// A rigid spherical cavity: the paper's epsilon -> 0 limit, a confinement with no shell DOFs.
// Every vertex of the covered bodies' contact surfaces is a sphere of its contact radius r (beam
// section radius, half the shell thickness); where it overlaps the wall, delta = |x - c| + r - R > 0,
// a Hertz repulsion with energy (2/5) k delta^(5/2) pushes it back (force k delta^(3/2),
// Johnson 1985: sphere on a flat rigid wall, k = 4/3 E* sqrt(r), E* = E / (1 - nu^2)).
// Frictionless; node-based, so element lengths should not exceed the contact radius by much.
// A node is placed at the body point it stands for (Element::node_point): the node itself on
// a beam, the limit point of a control node on a subdivision shell, whose wall force is then
// shared by the node's ring with the limit-mask weights.
#include <vector>

#include <tendril/interaction.hpp>

namespace tendril::cavity {

// Hertz wall law for one node: energy, d/d delta, d2/d delta2 at overlap delta (0 if delta <= 0).
struct WallLaw {
  double energy, first, second;
};
WallLaw hertz_wall(double k, double delta);

class RigidCavity final : public ContactModel {
 public:
  explicit RigidCavity(const InteractionArgs& args);
  const CouplingList& couplings() const override { return groups_; }
  std::vector<std::string> energy_parts() const override { return {"wall"}; }
  void evaluate(const StateView& state, LocalSink& sink) override;
  // "contacts": the number of points overlapping the wall at the state.
  std::vector<std::pair<std::string, double>> quantities(const StateView& state) const override;
  // One record per overlapping point: body, vertex, point, outward normal, gap, wall force.
  std::vector<ContactRecord> contacts(const StateView& state) const override;
  // Nodes a body inserts (growth by injection) get their points: no history to carry.
  bool follows_layout_changes() const override { return true; }
  void on_layout_change(const LayoutChange& change, const StateView& committed) override;
  std::uint64_t topology_version() const override { return version_; }

 private:
  void build_points();  // one group per vertex of the bodies' contact surfaces (or node)
  double stiffness_for(double r) const;
  // Point of group g at the state and its overlap delta with the wall of radius R.
  double overlap(const StateView& s, int g, double R, double x[3]) const;
  std::vector<BodyRef> bodies_;
  CouplingList groups_;          // one group per covered node: the nodes of its point (fixed topology)
  std::vector<std::vector<double>> weights_;  // per group, the weights of the group's nodes
  std::vector<double> radius_;   // contact radius per group
  std::vector<int> group_body_, group_vertex_;  // which body and vertex (or node) each group is
  std::uint64_t version_ = 0;
  double center_[3];
  double R_;
  double k_given_ = 0, E_ = 0, nu_ = 0;
  TimeFunctionPtr scale_;        // R(t) = R * scale(t): a shrinking cavity
};

}  // namespace tendril::cavity
