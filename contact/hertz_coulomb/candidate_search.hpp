#pragma once
// The candidate search of one step: boxes of every capsule and sheet triangle, one hierarchy per
// primitive kind, and the candidate pairs of the pair types a scene asks for, with the
// self-contact exclusion. Run once per step at the committed state; built the first time and
// refit afterwards (rebuilt when refitting has let the boxes grow too loose).
//
// Skin. A primitive's box is the box of its vertices (its core box), inflated by its contact
// half-thickness plus half the skin. A trial state is covered as long as every vertex stays
// within half the skin (per coordinate) of where it was searched: a primitive's surface then
// stays inside its box, so two primitives whose boxes do not overlap cannot touch, and two
// primitives approach by at most sqrt(3) skin. When a step is redone after a trial left the
// skin, the search is swept: each vertex's box holds it at both the committed and the trial
// positions, and the core boxes hold those boxes.
#include <array>
#include <cstdint>
#include <vector>

#include "bvh.hpp"
#include "hertz.hpp"
#include "self_exclusion.hpp"

namespace tendril::hertz_coulomb {

struct CapsuleSet {
  std::vector<std::array<int, 2>> vertices;  // into the capsule points
  std::vector<double> radius;
  std::vector<int> body;                     // filament index
  std::vector<double> s0, s1;                // arclength of the ends along the filament
  std::vector<double> ring_length;           // per filament: > 0 for a closed ring
  double exclusion_arclength = 0;            // neighbours closer along the filament never collide
};

struct SheetSet {
  std::vector<std::array<int, 3>> vertices;  // into the sheet points
  std::vector<double> thickness;
  std::vector<int> body;                     // sheet index
};

struct PairSelection {
  bool capsule_capsule = true, capsule_sheet = true, sheet_sheet = true;
};

struct SearchStats {
  std::uint64_t searches = 0, builds = 0, refits = 0;
  std::array<std::uint64_t, 3> type_searches{};  // per PairType: how often that type was searched
  std::array<std::uint64_t, 3> box_tests{};
};

class CandidateSearch {
 public:
  CandidateSearch(CapsuleSet capsules, SheetSet sheets, PairSelection selection, double skin);
  // Replaces the built-in self-contact exclusion (arclength from s0/s1, shared vertex ids) by
  // the caller's, e.g. the kernel's adjacency: excluded(i, j) for two capsules, two triangles.
  void set_exclusion(PairFilter capsules_excluded, PairFilter triangles_excluded);

  // The search at positions x (capsule points, sheet points); with sweep_* non-null the core
  // boxes also hold those positions.
  void search(const std::vector<Vec3>& capsule_points, const std::vector<Vec3>& sheet_points,
              const std::vector<Vec3>* sweep_capsule_points = nullptr,
              const std::vector<Vec3>* sweep_sheet_points = nullptr);
  // Whether a trial state is covered by the last search (see the top of this file).
  bool covers(const std::vector<Vec3>& capsule_points, const std::vector<Vec3>& sheet_points) const;

  // capsule_capsule: (capsule, capsule) with i < j; capsule_sheet: (capsule, triangle);
  // sheet_sheet: (triangle, triangle) with i < j.
  const CandidatePairs& pairs(PairType type) const { return pairs_[int(type)]; }
  const SearchStats& stats() const { return stats_; }
  // A resumed run continues the counts of the run it resumes.
  void restore_type_searches(const std::array<std::uint64_t, 3>& counts) { stats_.type_searches = counts; }
  const CapsuleSet& capsules() const { return capsules_; }
  const SheetSet& sheets() const { return sheets_; }
  const PairSelection& selection() const { return selection_; }
  double skin() const { return skin_; }
  // The skin of the next search (the caller may adapt it to the motion; >= 0).
  void set_skin(double skin);

 private:
  void boxes(const std::vector<Vec3>& cp, const std::vector<Vec3>& sp, const std::vector<Vec3>* scp,
             const std::vector<Vec3>* ssp);
  static double looseness(const std::vector<Aabb>& boxes);

  CapsuleSet capsules_;
  SheetSet sheets_;
  PairSelection selection_;
  double skin_;
  FilamentExclusion filament_exclusion_;
  SheetExclusion sheet_exclusion_;
  PairFilter capsules_excluded_, triangles_excluded_;
  std::vector<Aabb> capsule_core_, sheet_core_, capsule_boxes_, sheet_boxes_;
  // Per point: where it was searched (a swept search: both positions); used marks the points of
  // the primitives the selected pair types need.
  std::vector<Aabb> capsule_point_box_, sheet_point_box_;
  std::vector<char> capsule_point_used_, sheet_point_used_;
  Bvh capsule_tree_, sheet_tree_;
  bool built_ = false;
  double capsule_area_at_build_ = 0, sheet_area_at_build_ = 0;
  std::array<CandidatePairs, 3> pairs_;
  SearchStats stats_;
};

}  // namespace tendril::hertz_coulomb
