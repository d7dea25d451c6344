#include "parallel_split.hpp"

#include <algorithm>
#include <utility>

namespace tendril::loop_shell {
namespace {

struct Cut { std::vector<int> first, second, separator; };

Cut cut_at(const CouplingList& groups, int node_offset, std::vector<char>& mark, const std::vector<int>& sorted,
           std::size_t at) {
  Cut c;
  c.first.assign(sorted.begin(), sorted.begin() + at);
  for (int e : c.first)
    for (int k = 0; k < groups.group_size(e); ++k) mark[groups.group(e)[k] - node_offset] = 1;
  for (std::size_t i = at; i < sorted.size(); ++i) {
    const int e = sorted[i];
    bool touches = false;
    for (int k = 0; k < groups.group_size(e); ++k) touches |= mark[groups.group(e)[k] - node_offset] != 0;
    (touches ? c.separator : c.second).push_back(e);
  }
  for (int e : c.first)
    for (int k = 0; k < groups.group_size(e); ++k) mark[groups.group(e)[k] - node_offset] = 0;
  return c;
}

}  // namespace

ParallelPhases split_for_two_threads(const CouplingList& groups, int node_offset, int num_nodes,
                                     const std::vector<std::array<double, 3>>& centroid, int min_size,
                                     int max_phases) {
  ParallelPhases out;
  std::vector<int> rest(groups.size());
  for (int e = 0; e < groups.size(); ++e) rest[e] = e;
  std::vector<char> mark(num_nodes, 0);
  while (int(rest.size()) >= min_size && int(out.phases.size()) < max_phases) {
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (int e : rest)
      for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], centroid[e][k]); hi[k] = std::max(hi[k], centroid[e][k]); }
    int axis = 0;
    for (int k = 1; k < 3; ++k) if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    std::stable_sort(rest.begin(), rest.end(), [&](int a, int b) { return centroid[a][axis] < centroid[b][axis]; });
    Cut c = cut_at(groups, node_offset, mark, rest, rest.size() / 2);
    c = cut_at(groups, node_offset, mark, rest, (rest.size() - c.separator.size()) / 2);  // balance
    if (c.first.empty() || c.second.empty()) break;
    std::sort(c.first.begin(), c.first.end());
    std::sort(c.second.begin(), c.second.end());
    out.phases.push_back({std::move(c.first), std::move(c.second)});
    rest = std::move(c.separator);
  }
  std::sort(rest.begin(), rest.end());
  out.serial = std::move(rest);
  return out;
}

}  // namespace tendril::loop_shell
