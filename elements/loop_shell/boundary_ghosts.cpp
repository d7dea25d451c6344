#include "boundary_ghosts.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace tendril::loop_shell {

void add_boundary_ghosts(ControlNet& net) {
  if (!net.ghosts.empty()) throw std::invalid_argument("add_boundary_ghosts: net already has ghosts");
  std::map<std::pair<int, int>, int> third;  // directed edge -> opposite vertex
  for (const auto& t : net.triangles)
    for (int k = 0; k < 3; ++k) third[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  std::map<int, int> ghost_out, ghost_in;  // boundary vertex -> ghost of its outgoing / incoming boundary edge
  const std::size_t real_triangles = net.triangles.size();
  for (std::size_t i = 0; i < real_triangles; ++i) {
    const auto t = net.triangles[i];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if (third.count({b, a})) continue;  // interior edge
      const int g = net.num_real + int(net.ghosts.size());
      net.ghosts.push_back({{a, 1.0}, {b, 1.0}, {c, -1.0}});
      net.triangles.push_back({b, a, g});
      if (!ghost_out.emplace(a, g).second || !ghost_in.emplace(b, g).second)
        throw std::invalid_argument("loop_shell: vertex " + std::to_string(a) + " or " + std::to_string(b) +
                                    " lies on two boundary loops (non-manifold boundary)");
    }
  }
  for (const auto& [a, g_out] : ghost_out) {
    auto it = ghost_in.find(a);
    if (it == ghost_in.end()) throw std::invalid_argument("loop_shell: open boundary loop at vertex " + std::to_string(a));
    net.triangles.push_back({a, it->second, g_out});
  }
}

}  // namespace tendril::loop_shell
