#pragma once
// The assembly's scatter map (system.cpp) and the builder of the pattern and maps of models
// without ties (untied_pattern.cpp).
#include <cstdint>
#include <vector>

#include "tendril/contribution.hpp"
#include "tendril/model.hpp"
#include "tendril/sparse_matrix.hpp"

namespace tendril {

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
  std::vector<long> group_run_offset;  // per group, start in `runs`
  std::vector<Run> runs;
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
    tied_begin.clear();
    tied_w.clear();
  }
};

// K's pattern (every equation's diagonal, every pair of free DOFs some group couples; upper
// triangle unless `full`) and every contribution's map, for a model without ties. The same
// pattern and the same maps, entry for entry and in the same order, as the general builder in
// System::rebuild_pattern; K.pattern_id is left to the caller.
void build_untied_pattern(const Model& model, const std::vector<Contribution*>& contribs, bool full, SparseMatrix& K,
                          std::vector<ContributionMap>& maps);

}  // namespace tendril
