#include "refit_query.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <vector>

#include "aabb.hpp"
#include "bvh.hpp"
#include "self_exclusion.hpp"

namespace bench {
namespace hc = tendril::hertz_coulomb;

namespace {
double now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace

RefitQuery time_refit_query(const tendril::ContactGeometry& g, int reps) {
  const auto& segs = g.segments();
  const auto& tris = g.triangles();
  std::vector<hc::Vec3> x(std::size_t(g.num_vertices()));
  for (int v = 0; v < g.num_vertices(); ++v) x[v] = hc::Vec3(g.vertex_position(v));
  double r = 0, min_size = std::numeric_limits<double>::infinity();
  for (const auto& s : segs) r = std::max(r, s.radius), min_size = std::min(min_size, s.radius);
  for (const auto& t : tris) min_size = std::min(min_size, 0.5 * t.thickness);
  double h = 0;
  for (const auto& t : tris) h = std::max(h, t.thickness);
  const double skin = 0.5 * min_size;

  // Arclength along each chain (segments of a chain are consecutive, in order).
  std::vector<hc::FilamentExclusion::Segment> fs_segments(segs.size());
  std::vector<double> closed_length;
  double s = 0;
  std::size_t first = 0;  // the chain's first segment
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (i > 0 && segs[i].chain != segs[i - 1].chain) s = 0, first = i;
    const double l = (x[segs[i].v1] - x[segs[i].v0]).norm();
    fs_segments[i] = {segs[i].chain, s, s + l};
    s += l;
    if (int(closed_length.size()) <= segs[i].chain) closed_length.resize(std::size_t(segs[i].chain) + 1, 0.0);
    const bool last = i + 1 == segs.size() || segs[i + 1].chain != segs[i].chain;
    if (last && segs[i].v1 == segs[first].v0) closed_length[segs[i].chain] = s;  // a ring
  }
  const hc::FilamentExclusion filament_exclusion(fs_segments, closed_length, 4 * r);
  std::vector<hc::SheetExclusion::Triangle> st(tris.size());
  std::vector<std::array<int, 3>> tri_vertices(tris.size());
  std::vector<int> tri_body(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) {
    st[i] = {tris[i].body, {tris[i].v0, tris[i].v1, tris[i].v2}};
    tri_vertices[i] = {tris[i].v0, tris[i].v1, tris[i].v2};
    tri_body[i] = tris[i].body;
  }
  const hc::SheetExclusion sheet_exclusion(st);
  const hc::SheetReferenceExclusion reference(x, tri_vertices, tri_body, 2 * h);
  const hc::PairFilter accept_capsules = [&](int i, int j) { return !filament_exclusion.excluded(i, j); };
  const hc::PairFilter accept_triangles = [&](int i, int j) {
    return !sheet_exclusion.excluded(i, j) && !reference.excluded(i, j);
  };

  std::vector<hc::Aabb> seg_boxes(segs.size()), tri_boxes(tris.size());
  auto boxes = [&] {
    for (std::size_t i = 0; i < segs.size(); ++i)
      seg_boxes[i] = hc::segment_box(x[segs[i].v0], x[segs[i].v1], segs[i].radius + 0.5 * skin);
    for (std::size_t i = 0; i < tris.size(); ++i)
      tri_boxes[i] = hc::triangle_box(x[tris[i].v0], x[tris[i].v1], x[tris[i].v2], 0.5 * tris[i].thickness + 0.5 * skin);
  };
  hc::Bvh seg_tree, tri_tree;
  boxes();
  seg_tree.build(seg_boxes);
  tri_tree.build(tri_boxes);
  RefitQuery out;
  std::vector<double> t;
  hc::CandidatePairs ff, fs, ss;
  for (int k = 0; k < std::max(reps, 1); ++k) {
    const double t0 = now();
    boxes();
    seg_tree.refit(seg_boxes);
    tri_tree.refit(tri_boxes);
    ff.clear(), fs.clear(), ss.clear();
    seg_tree.self_pairs(accept_capsules, ff);
    seg_tree.pairs_with(tri_tree, {}, fs);
    tri_tree.self_pairs(accept_triangles, ss);
    t.push_back(now() - t0);
  }
  std::sort(t.begin(), t.end());
  out.seconds = t[t.size() / 2];
  out.ff = ff.size(), out.fs = fs.size(), out.ss = ss.size();
  return out;
}

}  // namespace bench
