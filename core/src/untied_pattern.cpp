// The pattern and scatter maps of a model without ties, from node adjacency: equations number
// the free DOFs in DOF order and DOFs go node by node (Model::number_equations), so in every
// column a coupled node's free DOFs are consecutive rows at an offset that is the same for all
// columns of the column's node. A map entry is then an addition, not a walk down the column
// (which, with contact stencils of ~16 nodes and columns of hundreds of rows, was most of a
// rebuild, and a rebuild comes with nearly every step once contacts move).
#include <algorithm>
#include <string>

#include "scatter_map.hpp"
#include "tendril/error.hpp"

namespace tendril {

void map_group(const PatternIndex& ix, const int* nodes, int s, const int* dof, int m, ContributionMap& map,
               GroupScratch& scratch) {
  const Model& model = *ix.model;
  const SparseMatrix& K = *ix.K;
  const bool full = ix.full;
  auto& [rows, local_node, offset, row_node, row_rank] = scratch;
  local_node.clear();
  for (int a = 0; a < s; ++a) local_node.insert(local_node.end(), model.node_dofs(nodes[a]), a);
  offset.assign(std::size_t(s) * s, 0);
  for (int bj = 0; bj < s; ++bj) {
    const auto first = ix.adj.begin() + ix.adj_ptr[nodes[bj]], last = ix.adj.begin() + ix.adj_ptr[nodes[bj] + 1];
    auto from = first;  // while the group's nodes ascend (contact stencils), search on from the last one
    int previous = -1;
    for (int ai = 0; ai < s; ++ai) {
      const int a = nodes[ai];
      if (!full && a > nodes[bj]) continue;
      if (a < previous) from = first;
      from = std::lower_bound(from, last, a);
      previous = a;
      offset[bj * s + ai] = ix.adj_row[from - ix.adj.begin()];
    }
  }
  rows.clear();
  for (int i = 0; i < m; ++i)
    if (const int I = model.equation(dof[i]); I >= 0) rows.push_back({I, i});
  // A contact stencil lists its nodes sorted, so its rows come sorted: no sort for those.
  if (!std::is_sorted(rows.begin(), rows.end())) std::sort(rows.begin(), rows.end());
  const int nr = int(rows.size());
  row_node.resize(nr);
  row_rank.resize(nr);
  for (int r = 0; r < nr; ++r) row_node[r] = local_node[rows[r].second], row_rank[r] = ix.rank[dof[rows[r].second]];
  bool open = false;  // the group has a run
  for (int j = 0; j < m; ++j) {
    const int J = model.equation(dof[j]);
    if (J < 0) continue;
    const int start = K.col_ptr[J];
    const int* o = offset.data() + std::size_t(local_node[j]) * s;
    for (int r = 0; r < nr; ++r) {
      if (!full && rows[r].first > J) break;
      map.add_entry(rows[r].second * m + j, start + o[row_node[r]] + row_rank[r], m, open);
    }
  }
}

std::pair<long, long> ContributionMap::lazy_group(int group) {
  if (lazy_run[2 * group] < 0) {
    const int d0 = group_dof_offset[group];
    lazy_run[2 * group] = long(runs.size());
    map_group(*index, couplings->group(group), couplings->group_size(group), dof.data() + d0,
              group_dof_offset[group + 1] - d0, *this, scratch);
    lazy_run[2 * group + 1] = long(runs.size());
  }
  return {lazy_run[2 * group], lazy_run[2 * group + 1]};
}

void build_untied_pattern(const Model& model, const std::vector<Contribution*>& contribs, bool full, SparseMatrix& K,
                          std::vector<ContributionMap>& maps, const std::vector<bool>& lazy) {
  const int n = model.num_equations(), num_nodes = model.num_nodes();
  auto ix = std::make_shared<PatternIndex>();
  ix->model = &model;
  ix->K = &K;
  ix->full = full;
  // Free DOFs per node, and each DOF's rank among its node's free ones.
  std::vector<int> nfree(num_nodes, 0);
  std::vector<int>& rank = ix->rank;
  rank.assign(model.num_dofs(), -1);
  for (int a = 0; a < num_nodes; ++a) {
    const int f = model.node_first_dof(a);
    for (int k = 0; k < model.node_dofs(a); ++k)
      if (model.equation(f + k) >= 0) rank[f + k] = nfree[a]++;
  }
  // Every contribution's groups in turn, their DOF lists, and the groups of each node.
  maps.resize(contribs.size());
  for (auto& map : maps) map.clear();
  std::vector<const int*> group_nodes;
  std::vector<int> group_size, incidence_ptr(num_nodes + 1, 0);
  for (std::size_t c = 0; c < contribs.size(); ++c) {
    const CouplingList& cl = contribs[c]->couplings();
    auto& map = maps[c];
    map.version = contribs[c]->topology_version();
    map.group_dof_offset.assign(1, 0);
    for (int g = 0; g < cl.size(); ++g) {
      const int* nodes = cl.group(g);
      const int size = cl.group_size(g);
      for (int a = 0; a < size; ++a) {
        const int node = nodes[a];
        if (node < 0 || node >= num_nodes)
          throw Error("a contribution couples node " + std::to_string(node) + ", which is outside the model");
        const int f = model.node_first_dof(node);
        for (int k = 0; k < model.node_dofs(node); ++k) map.dof.push_back(f + k);
        ++incidence_ptr[node + 1];
      }
      map.group_dof_offset.push_back(int(map.dof.size()));
      group_nodes.push_back(nodes);
      group_size.push_back(size);
    }
  }
  for (int a = 0; a < num_nodes; ++a) incidence_ptr[a + 1] += incidence_ptr[a];
  std::vector<int> incidence(incidence_ptr[num_nodes]);
  {
    std::vector<int> next(incidence_ptr.begin(), incidence_ptr.end() - 1);
    for (int g = 0; g < int(group_nodes.size()); ++g)
      for (int a = 0; a < group_size[g]; ++a) incidence[next[group_nodes[g][a]]++] = g;
  }
  // Nodes coupled with each node (sorted), and where each one's rows start in its columns.
  std::vector<int>&adj_ptr = ix->adj_ptr, &adj = ix->adj, &adj_row = ix->adj_row;
  adj_ptr.assign(num_nodes + 1, 0);
  std::vector<int> stamp(num_nodes, -1), before(num_nodes, 0), total(num_nodes, 0);
  for (int b = 0; b < num_nodes; ++b) {
    for (int e = incidence_ptr[b]; e < incidence_ptr[b + 1]; ++e) {
      const int g = incidence[e];
      for (int k = 0; k < group_size[g]; ++k)
        if (const int a = group_nodes[g][k]; stamp[a] != b) stamp[a] = b, adj.push_back(a);
    }
    std::sort(adj.begin() + adj_ptr[b], adj.end());
    adj_ptr[b + 1] = int(adj.size());
    int row = 0;
    for (int k = adj_ptr[b]; k < adj_ptr[b + 1]; ++k) {
      adj_row.push_back(row);
      if (adj[k] < b) before[b] += nfree[adj[k]];
      row += nfree[adj[k]];
    }
    total[b] = row;
  }
  // Columns: a node's coupled nodes' free DOFs (upper: those of nodes before it and its own up
  // to the diagonal); an equation of an uncoupled node keeps its diagonal only.
  K.n = n;  // the arrays keep their storage (see ContributionMap::clear)
  K.storage = full ? SparseMatrix::Storage::Full : SparseMatrix::Storage::Upper;
  K.col_ptr.assign(n + 1, 0);
  for (int b = 0; b < num_nodes; ++b) {
    const int f = model.node_first_dof(b);
    for (int k = 0; k < model.node_dofs(b); ++k)
      if (const int J = model.equation(f + k); J >= 0)
        K.col_ptr[J + 1] = adj_ptr[b] == adj_ptr[b + 1] ? 1 : full ? total[b] : before[b] + rank[f + k] + 1;
  }
  for (int j = 0; j < n; ++j) K.col_ptr[j + 1] += K.col_ptr[j];
  K.row.resize(std::size_t(K.col_ptr[n]));
  for (int b = 0; b < num_nodes; ++b) {
    const int f = model.node_first_dof(b);
    for (int k = 0; k < model.node_dofs(b); ++k) {
      const int J = model.equation(f + k);
      if (J < 0) continue;
      int p = K.col_ptr[J];
      if (adj_ptr[b] == adj_ptr[b + 1]) K.row[p] = J;
      for (int e = adj_ptr[b]; e < adj_ptr[b + 1]; ++e) {
        const int a = adj[e];
        if (!full && a > b) break;
        const int fa = model.node_first_dof(a);
        for (int ka = 0; ka < model.node_dofs(a); ++ka) {
          const int I = model.equation(fa + ka);
          if (I < 0) continue;
          if (!full && I > J) break;
          K.row[p++] = I;
        }
      }
    }
  }
  K.value.assign(K.row.size(), 0.0);
  // Maps, in the general builder's order: per group, its columns in local order, each with the
  // group's rows by equation (map_group). A lazy map only notes where its groups' lists are.
  GroupScratch scratch;
  int gid = 0;
  for (std::size_t c = 0; c < maps.size(); ++c) {
    auto& map = maps[c];
    const int groups = int(map.group_dof_offset.size()) - 1;
    if (c < lazy.size() && lazy[c]) {
      map.lazy = true;
      map.lazy_run.assign(2 * std::size_t(groups), -1);
      map.couplings = &contribs[c]->couplings();
      map.index = ix;
      if (!map.lock) map.lock = std::make_shared<std::mutex>();
      gid += groups;
      continue;
    }
    map.group_run_offset.assign(1, 0);
    for (int g = 0; g < groups; ++g, ++gid) {
      const int d0 = map.group_dof_offset[g];
      map_group(*ix, group_nodes[gid], group_size[gid], map.dof.data() + d0, map.group_dof_offset[g + 1] - d0, map,
                scratch);
      map.group_run_offset.push_back(long(map.runs.size()));
    }
  }
}

}  // namespace tendril
