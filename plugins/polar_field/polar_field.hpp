#pragma once
// An attractive central force field (the paper's Supplementary Note 3): every node of the
// covered bodies has the potential Phi(rho) = k rho^p, p >= 1, rho its distance from the
// centre. The centre is fixed in space, or the centroid of the covered nodes, which follows
// them (then the field only confines, it does not hold the bodies in place).
//
// With y_a = x_a - c and h_a = d2Phi/dy2 = k p rho^(p-2) [I + (p-2) n n^T]:
//   fixed centre: g_a = k p rho^(p-1) n_a, K_aa = h_a (one group per node);
//   centroid c = (1/P) sum_b x_b: g_a = f_a - (1/P) sum_b f_b and
//   K_ab = delta_ab h_a - (h_a + h_b)/P + (1/P^2) sum_c h_c (one group of all nodes: a dense
//   block, so this form is meant for bodies of up to a few hundred nodes).
// A node stands at its body point (Element::node_point): the node itself on a beam, the
// limit point of a subdivision shell's control node, shared with the limit-mask weights.
#include <cstdint>
#include <vector>

#include <tendril/interaction.hpp>

namespace tendril::polar {

class PolarField final : public ContactModel {
 public:
  explicit PolarField(const InteractionArgs& args);
  const CouplingList& couplings() const override { return groups_; }
  std::vector<std::string> energy_parts() const override { return {"field"}; }
  void evaluate(const StateView& state, LocalSink& sink) override;
  // Nodes inserted by a growing body (injection) are covered from the next step on.
  bool follows_layout_changes() const override { return true; }
  void on_layout_change(const LayoutChange& change, const StateView& committed) override;
  std::uint64_t topology_version() const override { return version_; }

 private:
  // One field point: the nodes of its body point (as local indices of its group) and weights.
  struct Point {
    std::vector<int> local;
    std::vector<double> weight;
  };
  void build_points();  // points and groups of the covered bodies' nodes
  void evaluate_group(const StateView& s, int group, const std::vector<int>& points, bool centroid,
                      double strength, LocalSink& sink) const;

  std::vector<BodyRef> bodies_;
  std::uint64_t version_ = 0;  // counts layout changes
  CouplingList groups_;
  std::vector<Point> points_;
  std::vector<std::vector<int>> group_points_;  // per group, the points it holds
  double k_ = 0, p_ = 1;
  TimeFunctionPtr scale_;         // k(t) = k * scale(t): a field switched on gradually
  bool centroid_ = false;
  double center_[3] = {0, 0, 0};
};

}  // namespace tendril::polar
