#include "limit_mask.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace tendril::loop_shell {

std::vector<Weights> limit_masks(const ControlNet& net) {
  const int nv = net.num_vertices();
  std::vector<std::vector<int>> ring(nv);
  std::vector<int> fan_size(nv, 0);
  for (const auto& t : net.triangles)
    for (int k = 0; k < 3; ++k) {
      ++fan_size[t[k]];
      for (int j = 1; j < 3; ++j) {
        const int o = t[(k + j) % 3];
        if (std::find(ring[t[k]].begin(), ring[t[k]].end(), o) == ring[t[k]].end()) ring[t[k]].push_back(o);
      }
    }
  // A vertex (real or ghost) as weights over real nodes.
  auto add_vertex = [&](int v, double w, std::map<int, double>& acc) {
    if (v < net.num_real) {
      acc[v] += w;
      return;
    }
    for (const auto& [r, g] : net.ghosts[v - net.num_real]) acc[r] += w * g;
  };
  std::vector<Weights> masks(net.num_real);
  for (int i = 0; i < net.num_real; ++i) {
    std::map<int, double> acc;
    const int n = int(ring[i].size());
    if (n == fan_size[i] && n >= 3) {  // closed fan
      const double c = 3.0 / 8.0 + 0.25 * std::cos(2 * M_PI / n);
      const double beta = (5.0 / 8.0 - c * c) / n, chi = 1.0 / (3.0 / (8.0 * beta) + n);
      acc[i] += 1 - n * chi;
      for (int o : ring[i]) add_vertex(o, chi, acc);
    } else {
      acc[i] = 1.0;
    }
    for (const auto& [r, w] : acc)
      if (w != 0) masks[i].emplace_back(r, w);
  }
  return masks;
}

}  // namespace tendril::loop_shell
