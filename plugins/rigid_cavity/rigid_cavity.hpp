#pragma once
// A rigid wall: a spherical cavity (the paper's epsilon -> 0 limit, a confinement with no shell
// DOFs) or a plane (infinite, or a finite rectangular plate) for incline and rolling tests.
// Every vertex of the covered bodies' contact surfaces is a sphere of its contact radius r
// (beam section radius, half the shell thickness) that meets the wall with the shared point
// law of contact/law: Hertz's spring (R* = r, 1/E* = (1 - nu_b^2)/E_b + (1 - nu_w^2)/E_w, a
// rigid wall by default), the Kelvin–Voigt dashpot, and Coulomb stick–slip friction with a
// stick anchor per point, fixed in space (the wall does not move tangentially).
// Node-based, so element lengths should not exceed the contact radius by much. A node is placed
// at the body point it stands for (Element::node_point): the node itself on a beam, the limit
// point of a control node on a subdivision shell, whose wall force is then shared by the node's
// ring with the limit-mask weights.
//
// Step transaction: begin_step lags each touching point's normal, normal force and Mindlin k_t
// (the symmetric friction tangent) and takes its committed anchor; accept_step commits the
// trial anchors of the accepted state; a rejected step leaves them as they were; the anchors
// and the dissipated energies are the checkpointed history.
#include <array>
#include <map>
#include <memory>
#include <vector>

#include <tendril/interaction.hpp>

#include "wall_shapes.hpp"

namespace tendril::cavity {

using contact_law::FrictionHistory;
using contact_law::PointLag;
using contact_law::PointLaw;
using contact_law::PointResult;

class RigidCavity final : public ContactModel {
 public:
  explicit RigidCavity(const InteractionArgs& args);
  const CouplingList& couplings() const override { return groups_; }
  std::vector<std::string> energy_parts() const override { return {"wall"}; }
  bool conservative() const override;
  void evaluate(const StateView& state, LocalSink& sink) override;
  void begin_step(const StateView& committed, const StepContext& ctx) override;
  void accept_step(const StateView& trial) override;
  std::vector<double> save_history() const override;
  void load_history(const std::vector<double>& h) override;
  // contacts (points overlapping the wall), stick, slip, contact_energy, dissipated_friction,
  // dissipated_damping, friction_evaluations (friction updates evaluated so far).
  std::vector<std::pair<std::string, double>> quantities(const StateView& state) const override;
  // One record per overlapping point: body, vertex, point, normal towards the wall, gap,
  // normal and friction force.
  std::vector<ContactRecord> contacts(const StateView& state) const override;
  // Nodes a body inserts (growth by injection) get their points; the points of the nodes there
  // were keep their group numbers (the growing body is the last) and so their anchors.
  bool follows_layout_changes() const override { return true; }
  void on_layout_change(const LayoutChange& change, const StateView& committed) override;
  std::uint64_t topology_version() const override { return version_; }

 private:
  void build_points();  // one group per vertex of the bodies' contact surfaces (or node)
  // Point of group g at the state, its velocity (if the state has one), the wall's distance
  // field there at the state's time; false where the wall has no normal.
  Vec3 point(const StateView& s, int g) const;
  bool velocity(const StateView& s, int g, Vec3& v) const;
  bool wall_distance(double t, const Vec3& x, contact_law::SurfaceDistance& d) const;
  PointResult result_at(const StateView& s, int g) const;
  // A beam node's point (one node with rotations) slips at its section's surface point facing
  // the wall, x - r dR m0 (contact_law/section_slip.hpp); false for other points.
  bool section(const StateView& s, int g, contact_law::SectionPoint& p) const;

  std::vector<BodyRef> bodies_;
  CouplingList groups_;          // one group per covered node: the nodes of its point (fixed topology)
  std::vector<std::vector<double>> weights_;  // per group, the weights of the group's nodes
  std::vector<int> group_body_, group_vertex_;  // which body and vertex (or node) each group is
  std::vector<PointLaw> laws_;   // per group (radius, k, materials, mass)
  bool plane_ = false;
  SphereWall sphere_;
  double R_ = 0;
  TimeFunctionPtr scale_;        // R(t) = R * scale(t): a shrinking cavity
  PlaneWall wall_plane_;
  std::uint64_t version_ = 0;
  // What build_points needs to give every point its law.
  std::vector<contact_law::Elastic> material_;  // per body; empty when a given k needs none
  contact_law::Elastic wall_;
  contact_law::Damping damping_;
  contact_law::FrictionCoefficients mu_;
  bool k_given_ = false;
  double k_ = 0;

  std::vector<PointLag> lag_;                 // per group, at the step's beginning
  std::vector<double> q_begin_;               // per group with rotations: its node's orientation then
  std::vector<FrictionHistory> history_;      // per group, at the step's beginning
  std::map<int, FrictionHistory> committed_;  // anchors of the points in contact
  double dissipated_friction_ = 0, dissipated_damping_ = 0;  // committed totals
  std::uint64_t friction_evaluations_ = 0;
  // The accepted state is reported (energy, stick and slip) with its step's lag and history: the
  // points acting in it keep them here, and a checkpoint keeps them, so a resumed run reports
  // its first state as the uninterrupted run did (its first look there is not counted either).
  struct ReportedPoint {
    int group;
    PointLag lag;
    FrictionHistory history;
    std::array<double, 4> q_begin;
  };
  std::vector<ReportedPoint> reported_;
  bool restore_reported_ = false, uncounted_ = false;
};

}  // namespace tendril::cavity
