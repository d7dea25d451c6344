#pragma once
// The assembly's scatter map (system.cpp) and the builder of the pattern and maps of models
// without ties (untied_pattern.cpp).
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "tendril/contribution.hpp"
#include "tendril/model.hpp"
#include "tendril/sparse_matrix.hpp"

namespace tendril {

// What a group's map entries are computed from, kept by build_untied_pattern for the groups it
// maps lazily: each DOF's rank among its node's free DOFs, and per node the nodes coupled with
// it (sorted) with the row at which each one's rows start in the node's columns.
struct PatternIndex {
  const Model* model = nullptr;
  const SparseMatrix* K = nullptr;  // its col_ptr (the pattern the index belongs to)
  bool full = false;
  std::vector<int> rank, adj_ptr, adj, adj_row;
};

// Scratch of the group mapper (kept so a rebuild or a lazy map does not allocate per group).
struct GroupScratch {
  std::vector<std::pair<int, int>> rows;
  std::vector<int> local_node, offset, row_node, row_rank;
};

// Scatter map of one contribution for one coupling topology.
struct ContributionMap {
  std::uint64_t version = ~std::uint64_t(0);
  std::vector<int> group_dof_offset;  // per group, start in `dof`
  std::vector<int> dof;               // global DOF per local entry
  // Per plain group, the local entries (i * m + j) that are added and their CSC positions:
  // only entries of free equations (upper-triangle ones unless the pattern is full), so the
  // scatter loop has no branch (a branch on every local entry mispredicts about half the time:
  // local and equation orders differ). Stored as runs: run (pos, local, len) adds the local
  // entries local + k m (rows i, i + 1, ... of one column j) to the slots pos + k, k < len. A
  // node's free DOFs are consecutive rows of every column, so a run is mostly a node's 3 or 6
  // rows, and one index pair serves them all (the maps of a contact step are 2-3x smaller to
  // build and to read). The entries, and so the additions, keep their order.
  struct Run {
    int pos, local, len;
  };
  std::vector<long> group_run_offset;  // per group, start in `runs` (eager maps)
  std::vector<Run> runs;
  // A lazy map (a contact model's: of its ~2e5 candidate groups at the paper's size a few
  // percent touch and add a block) maps a group at its first add, under `lock` (a contribution
  // may add from several threads). lazy_run holds per group [begin, end) in `runs`, -1 until
  // mapped; the pattern itself holds every group's couplings all the same.
  bool lazy = false;
  std::vector<long> lazy_run;
  const CouplingList* couplings = nullptr;
  std::shared_ptr<const PatternIndex> index;
  std::shared_ptr<std::mutex> lock;
  GroupScratch scratch;
  // The runs of a lazy map's group, mapped now if they were not (call under `lock`).
  std::pair<long, long> lazy_group(int group);
  // Groups that touch a tie's slave (empty without ties): their local entry k = i m + j goes
  // to several slots with weights (T^T K T). They are summed into a buffer of the slots
  // `tied_slot` under a lock and added to the matrix after the contribution's evaluate: a
  // slave and its masters may belong to groups another thread adds at the same time.
  std::vector<int> group_tied;        // per group: -1 (plain, uses `local`/`pos`) or into tied_begin
  std::vector<long> tied_begin;       // per tied group, start in tied_k / tied_c / tied_w
  std::vector<int> tied_k;            // local entry
  std::vector<int> tied_c;            // index into tied_slot
  std::vector<double> tied_w;         // product of the two weights
  std::vector<int> tied_slot;         // CSC positions the tied groups touch

  // Appends entry (local, pos) of the group being mapped (local size m), extending its last
  // run when the entry continues it; `open` (false at the group's start) says the group has one.
  void add_entry(int local, int pos, int m, bool& open) {
    if (open) {
      Run& r = runs.back();
      if (r.pos + r.len == pos && r.local + r.len * m == local) {
        ++r.len;
        return;
      }
    }
    runs.push_back({pos, local, 1});
    open = true;
  }
  // Empties every list but keeps the storage: a rebuild per step reuses it (fresh pages of
  // several hundred MB cost page faults at the paper's size).
  void clear() {
    version = ~std::uint64_t(0);
    for (auto* v : {&group_dof_offset, &dof, &group_tied, &tied_k, &tied_c, &tied_slot}) v->clear();
    group_run_offset.clear();
    runs.clear();
    lazy = false;
    lazy_run.clear();
    couplings = nullptr;
    index.reset();
    tied_begin.clear();
    tied_w.clear();
  }
};

// K's pattern (every equation's diagonal, every pair of free DOFs some group couples; upper
// triangle unless `full`) and every contribution's map, for a model without ties. The same
// pattern and the same maps, entry for entry and in the same order, as the general builder in
// System::rebuild_pattern (a lazy map's groups each in their own order once mapped);
// K.pattern_id is left to the caller.
// lazy[c]: contribution c's groups are mapped at their first add (ContributionMap::lazy).
void build_untied_pattern(const Model& model, const std::vector<Contribution*>& contribs, bool full, SparseMatrix& K,
                          std::vector<ContributionMap>& maps, const std::vector<bool>& lazy);

// Appends the runs of one group (its nodes, its local DOF list) to map.runs: the entries, in the
// general builder's order, of the pattern `ix` indexes.
void map_group(const PatternIndex& ix, const int* nodes, int s, const int* dof, int m, ContributionMap& map,
               GroupScratch& scratch);

}  // namespace tendril
