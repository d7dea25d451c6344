#include "contact_law/node_masses.hpp"

namespace tendril::contact_law {
namespace {

// Collects the row sums of the x-translation rows of the local mass matrices.
class MassSink final : public LocalSink {
 public:
  MassSink(const CouplingList& groups, const StateView& s, std::vector<double>& mass) : groups_(groups), s_(s), mass_(mass) {
    request_.energy = false;
    request_.force = false;
    request_.tangent = true;
  }
  void add(int group, const double*, const double* M) override {
    if (!M) return;
    const int* nodes = groups_.group(group);
    const int n = groups_.group_size(group);
    std::vector<int> offset(n + 1, 0);
    for (int k = 0; k < n; ++k) offset[k + 1] = offset[k] + s_.dofs(nodes[k]);
    const int m = offset[n];
    for (int k = 0; k < n; ++k) {
      double row = 0;
      for (int l = 0; l < n; ++l) row += M[std::size_t(offset[k]) * m + offset[l]];
      mass_[nodes[k]] += row;
    }
  }
  void add_energy(int, double) override {}

 private:
  const CouplingList& groups_;
  const StateView& s_;
  std::vector<double>& mass_;
};

}  // namespace

std::vector<double> node_masses(const std::vector<BodyRef>& bodies, const StateView& s) {
  std::vector<double> mass(s.num_nodes, 0.0);
  for (const auto& b : bodies) {
    if (!b.element || !b.element->has_mass()) continue;
    MassSink sink(b.element->couplings(), s, mass);
    const_cast<Element*>(b.element)->mass(s, sink);
  }
  return mass;
}

}  // namespace tendril::contact_law
