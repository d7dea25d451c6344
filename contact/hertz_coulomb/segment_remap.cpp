#include "segment_remap.hpp"

#include <map>
#include <utility>

namespace tendril::hertz_coulomb {

std::vector<std::vector<int>> remap_segments(const std::vector<std::array<int, 2>>& old_nodes,
                                             const std::vector<std::array<int, 2>>& new_nodes, int old_num_nodes) {
  std::map<std::pair<int, int>, int> by_ends;
  std::multimap<int, int> from;  // first end -> new capsules starting there
  for (int k = 0; k < int(new_nodes.size()); ++k) {
    by_ends.emplace(std::make_pair(new_nodes[k][0], new_nodes[k][1]), k);
    from.emplace(new_nodes[k][0], k);
  }
  std::vector<std::vector<int>> out(old_nodes.size());
  for (std::size_t s = 0; s < old_nodes.size(); ++s) {
    const auto [a, b] = old_nodes[s];
    if (auto it = by_ends.find({a, b}); it != by_ends.end()) {
      out[s] = {it->second};
      continue;
    }
    // Split: follow inserted nodes from a until b (each inserted node starts exactly one capsule).
    std::vector<int> chain;
    int at = a;
    for (std::size_t guard = 0; guard <= new_nodes.size(); ++guard) {
      int next = -1;
      for (auto [it, end] = from.equal_range(at); it != end; ++it) {
        const int e = new_nodes[it->second][1];
        if (e == b || e >= old_num_nodes) {
          next = it->second;
          if (e == b) break;
        }
      }
      if (next < 0) break;
      chain.push_back(next);
      at = new_nodes[next][1];
      if (at == b) {
        out[s] = chain;
        break;
      }
    }
  }
  return out;
}

}  // namespace tendril::hertz_coulomb
