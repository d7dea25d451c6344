#pragma once
// Tiny contributions for kernel tests, with energies simple enough to assemble by hand:
// linear springs E = 1/2 k |x_b - x_a - d|^2 with a rest vector d (no rotation dependence).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tendril/element.hpp"
#include "tendril/interaction.hpp"
#include "tendril/registry.hpp"

namespace tendril::test {

using Vec3 = std::array<double, 3>;

// Adds spring (a, b) to a group's local force and tangent; `stride` is the DOFs per node in the
// group (3 or 6), translations first.
void add_spring(const StateView& s, int a, int b, double k, const Vec3& d, int stride, LocalSink& sink, int group,
                double& energy);

// One body; a spring along each mesh cell (2-node cells) with rest vector d. 3 or 6 DOFs per
// node (the rotational DOFs carry no energy). Keeps a history vector for save/restore tests.
// With a circulation c != 0 each cell also carries the circulatory (follower-like) force
// g_b = -g_a = c e_z x (x_b - x_a): no potential, a non-symmetric tangent c [e_z]x.
class SpringElement final : public Element {
 public:
  SpringElement(const ElementArgs& args, double k, Vec3 d, int dofs_per_node, double circulation = 0.0);
  bool symmetric_tangent() const override { return circulation_ == 0.0; }
  bool conservative() const override { return circulation_ == 0.0; }
  int dofs_per_node() const override { return dofs_; }
  const CouplingList& couplings() const override { return groups_; }
  std::vector<std::string> energy_parts() const override { return {"spring"}; }
  void evaluate(const StateView& state, LocalSink& sink) override;
  std::vector<double> save_history() const override { return history; }
  void load_history(const std::vector<double>& h) override { history = h; }

  std::vector<double> history;
  int evaluations = 0;

 private:
  void add_circulation(const StateView& s, int group, LocalSink& sink) const;
  double k_;
  Vec3 d_;
  int dofs_;
  double circulation_;
  CouplingList groups_;
};

// Springs (rest vector 0) between node pairs that appear during a run, like contact pairs:
// every add_pair() changes couplings() and bumps topology_version().
class PairSprings final : public ContactModel {
 public:
  explicit PairSprings(double k) : k_(k) {}
  void add_pair(int a, int b) {
    pairs_.add({a, b});
    active_.push_back(true);
    ++version_;
  }
  // An inactive pair adds nothing (a contact candidate that does not touch); the couplings stay.
  void set_active(int pair, bool on) { active_[pair] = on; }
  const CouplingList& couplings() const override { return pairs_; }
  std::uint64_t topology_version() const override { return version_; }
  std::vector<std::string> energy_parts() const override { return {"pair"}; }
  void evaluate(const StateView& state, LocalSink& sink) override;

 private:
  double k_;
  CouplingList pairs_;
  std::vector<bool> active_;
  std::uint64_t version_ = 0;
};

// Registers element type "test_rod": a SpringElement with k = material.E and d = the mesh's
// first cell vector, plus parameters of every type for the validation tests:
//   material.E (Pa, > 0, required), material.nu (-, (-1, 0.5), 0.3), section.shape
//   (circle|square), rotations (bool: 6 DOFs per node), layers (integer >= 1),
//   offset (3 reals), history (a time function, >= 0 at t = 0), circulation (a real, 0: the
//   circulatory force of SpringElement, which makes the tangent non-symmetric).
void register_test_rod(Registry& r);

}  // namespace tendril::test
