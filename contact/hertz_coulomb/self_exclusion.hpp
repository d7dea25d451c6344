#pragma once
// Which primitives of one body never collide with each other: neighbours along a filament
// within a given arclength (their capsules overlap by construction at the joints), and sheet
// triangles that share a vertex (the one-ring of any of their vertices), and sheet triangles
// that lie closer than a few thicknesses in the reference configuration.
#include <array>
#include <vector>

#include "closest_pair.hpp"

namespace tendril::hertz_coulomb {

// Segments of filaments: segment i lies on body[i] between arclengths s0[i] and s1[i]; a closed
// filament (ring) of length L[body] measures arclength around the ring.
class FilamentExclusion {
 public:
  struct Segment {
    int body = 0;
    double s0 = 0, s1 = 0;
  };
  // bodies_closed_length[b] > 0 for a ring of that length, 0 for an open filament.
  FilamentExclusion(std::vector<Segment> segments, std::vector<double> bodies_closed_length, double arclength);
  // True when i and j are on one filament and the arclength between them is below the limit.
  bool excluded(int i, int j) const;

 private:
  std::vector<Segment> segments_;
  std::vector<double> closed_length_;
  double arclength_;
};

// Sheet triangles by their vertex ids (unique per body, or global).
class SheetExclusion {
 public:
  struct Triangle {
    int body = 0;
    std::array<int, 3> vertices{};
  };
  explicit SheetExclusion(std::vector<Triangle> triangles) : triangles_(std::move(triangles)) {}
  // True when i and j are on one sheet and share a vertex.
  bool excluded(int i, int j) const;

 private:
  std::vector<Triangle> triangles_;
};

// Triangles of one sheet whose middle surfaces are closer than `distance` in the reference
// (stress-free) configuration never collide: a thick sheet's neighbouring triangles would
// otherwise overlap (gap = distance - h < 0 wherever edges are shorter than h) and press on
// each other at rest, and a sheet cannot fold onto itself within about pi h / 2 of geodesic
// distance. For each triangle, the sorted ids of such triangles of the same body.
class SheetReferenceExclusion {
 public:
  SheetReferenceExclusion() = default;
  // `points`: reference positions of the sheet points; `triangles`, `body`: as in SheetSet.
  SheetReferenceExclusion(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles,
                          const std::vector<int>& body, double distance);
  bool built() const { return built_; }
  bool excluded(int i, int j) const;
  std::size_t pairs() const;  // excluded (unordered) pairs

 private:
  bool built_ = false;
  std::vector<std::vector<int>> near_;
};

}  // namespace tendril::hertz_coulomb
