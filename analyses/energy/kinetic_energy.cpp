#include "kinetic_energy.hpp"

#include <mutex>
#include <vector>

#include <tendril/sink.hpp>

namespace tendril::analyses {
namespace {

// Receives the local mass blocks (as "tangents") and accumulates 1/2 v_g^T M_g v_g.
// Elements may call add() from several threads for groups without common nodes.
class KineticSink final : public LocalSink {
 public:
  KineticSink(const CouplingList& groups, const StateView& s) : groups_(groups), s_(s) {
    request_.energy = false;
    request_.force = false;
    request_.tangent = true;
  }
  void add(int group, const double*, const double* M) override {
    if (!M) return;
    const int* nodes = groups_.group(group);
    const int count = groups_.group_size(group);
    std::vector<double> v;
    for (int i = 0; i < count; ++i) {
      const double* vn = s_.vel(nodes[i]);
      v.insert(v.end(), vn, vn + s_.dofs(nodes[i]));
    }
    const std::size_t m = v.size();
    double t = 0;
    for (std::size_t r = 0; r < m; ++r) {
      if (v[r] == 0.0) continue;
      double row = 0;
      for (std::size_t c = 0; c < m; ++c) row += M[r * m + c] * v[c];
      t += v[r] * row;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    twice_t_ += t;
  }
  void add_energy(int, double) override {}
  double value() const { return 0.5 * twice_t_; }

 private:
  const CouplingList& groups_;
  const StateView& s_;
  std::mutex mutex_;
  double twice_t_ = 0;
};

}  // namespace

double kinetic_energy(Element& element, const StateView& s) {
  if (!element.has_mass() || !s.v) return 0.0;
  KineticSink sink(element.couplings(), s);
  element.mass(s, sink);
  return sink.value();
}

}  // namespace tendril::analyses
