#include "tendril/contact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "tendril/error.hpp"

namespace tendril {

ContactGeometry::ContactGeometry(const std::vector<BodyRef>& bodies) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!bodies[b].element) continue;
    const ContactSurface s = bodies[b].element->contact_surface();
    const int v0 = num_vertices();
    for (int v = 0; v < s.num_vertices(); ++v) {
      for (int k = s.vertex_offset[v]; k < s.vertex_offset[v + 1]; ++k) {
        const NodeWeight& t = s.vertex_terms[k];
        if (t.node < bodies[b].first_node || t.node >= bodies[b].first_node + bodies[b].num_nodes)
          throw Error("body '" + bodies[b].name + "': contact vertex " + std::to_string(v) + " uses node " +
                      std::to_string(t.node) + ", which is not the body's");
        vertex_terms_.push_back(t);
      }
      vertex_offset_.push_back(int(vertex_terms_.size()));
      vertex_body_.push_back(int(b));
    }
    auto check = [&](int v) {
      if (v < 0 || v >= s.num_vertices())
        throw Error("body '" + bodies[b].name + "': a contact primitive names vertex " + std::to_string(v) +
                    " of " + std::to_string(s.num_vertices()));
      return v0 + v;
    };
    for (const auto& seg : s.segments) segments_.push_back({check(seg.v0), check(seg.v1), seg.radius, int(b), -1});
    for (const auto& t : s.triangles) triangles_.push_back({check(t.v0), check(t.v1), check(t.v2), t.thickness, int(b)});
  }
  // Chains: walk segments joined at vertices of degree 2 (a filament); a branch point ends them.
  std::vector<std::vector<int>> at_vertex(num_vertices());
  for (int i = 0; i < int(segments_.size()); ++i) {
    at_vertex[segments_[i].v0].push_back(i);
    at_vertex[segments_[i].v1].push_back(i);
  }
  segment_chain_index_.assign(segments_.size(), -1);
  auto other = [&](int seg, int v) { return segments_[seg].v0 == v ? segments_[seg].v1 : segments_[seg].v0; };
  auto next_segment = [&](int seg, int v) {
    if (at_vertex[v].size() != 2) return -1;
    return at_vertex[v][0] == seg ? at_vertex[v][1] : at_vertex[v][0];
  };
  for (int start = 0; start < int(segments_.size()); ++start) {
    if (segments_[start].chain >= 0) continue;
    // Walk back to an end of the chain (or all the way round a loop).
    int seg = start, v = segments_[start].v0;
    for (;;) {
      const int prev = next_segment(seg, v);
      if (prev < 0 || prev == start) break;
      v = other(prev, v);
      seg = prev;
    }
    const int chain = int(chains_.size());
    chains_.emplace_back();
    bool closed = false;
    // Walk forward from seg, leaving through the vertex that is not v.
    int from = v;
    for (;;) {
      segments_[seg].chain = chain;
      segment_chain_index_[seg] = int(chains_[chain].size());
      chains_[chain].push_back(seg);
      const int out = other(seg, from);
      const int nxt = next_segment(seg, out);
      if (nxt < 0) break;
      if (segments_[nxt].chain == chain) {
        closed = true;
        break;
      }
      from = out;
      seg = nxt;
    }
    chain_closed_.push_back(closed);
  }
  segment_s_.assign(segments_.size(), 0.0);
  chain_length_.assign(chains_.size(), 0.0);
  // Vertex neighbours through triangles.
  vertex_neighbours_.assign(num_vertices(), {});
  for (const auto& t : triangles_) {
    const int v[3] = {t.v0, t.v1, t.v2};
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c)
        if (a != c) vertex_neighbours_[v[a]].push_back(v[c]);
  }
  for (auto& n : vertex_neighbours_) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  x_.assign(3 * num_vertices(), 0.0);
  segment_box_.resize(segments_.size());
  triangle_box_.resize(triangles_.size());
}

void ContactGeometry::refresh(const StateView& s) {
  const int nv = num_vertices();
  for (int v = 0; v < nv; ++v) {
    double p[3] = {0, 0, 0};
    for (int k = vertex_offset_[v]; k < vertex_offset_[v + 1]; ++k) {
      const double* xn = s.pos(vertex_terms_[k].node);
      const double w = vertex_terms_[k].weight;
      for (int i = 0; i < 3; ++i) p[i] += w * xn[i];
    }
    for (int i = 0; i < 3; ++i) x_[3 * v + i] = p[i];
  }
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    Box b;
    b.add(vertex_position(segments_[i].v0));
    b.add(vertex_position(segments_[i].v1));
    b.inflate(segments_[i].radius);
    segment_box_[i] = b;
  }
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    Box b;
    b.add(vertex_position(triangles_[i].v0));
    b.add(vertex_position(triangles_[i].v1));
    b.add(vertex_position(triangles_[i].v2));
    b.inflate(0.5 * triangles_[i].thickness);
    triangle_box_[i] = b;
  }
  for (std::size_t c = 0; c < chains_.size(); ++c) {
    double s_acc = 0;
    for (int seg : chains_[c]) {
      segment_s_[seg] = s_acc;
      const double* a = vertex_position(segments_[seg].v0);
      const double* b = vertex_position(segments_[seg].v1);
      s_acc += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
    chain_length_[c] = s_acc;
  }
}

double ContactGeometry::arclength_between(int a, int b) const {
  const int c = segments_[a].chain;
  if (c < 0 || c != segments_[b].chain) return std::numeric_limits<double>::infinity();
  if (a == b) return 0.0;
  const int ia = segment_chain_index_[a], ib = segment_chain_index_[b];
  const int lo = ia < ib ? a : b, hi = ia < ib ? b : a;
  const int span = std::abs(ia - ib);
  if (span == 1) return 0.0;
  // From the end of the earlier segment to the start of the later one.
  const auto seg_len = [&](int seg) {
    const double* p = vertex_position(segments_[seg].v0);
    const double* q = vertex_position(segments_[seg].v1);
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  };
  const double direct = segment_s_[hi] - (segment_s_[lo] + seg_len(lo));
  if (!chain_closed_[c]) return direct;
  if (span == int(chains_[c].size()) - 1) return 0.0;  // first and last of a loop are neighbours
  const double around = chain_length_[c] - (segment_s_[hi] + seg_len(hi)) + segment_s_[lo];
  return std::min(direct, around);
}

bool ContactGeometry::triangles_adjacent(int ta, int tb, int rings) const {
  const Triangle& A = triangles_[ta];
  const Triangle& B = triangles_[tb];
  const int va[3] = {A.v0, A.v1, A.v2}, vb[3] = {B.v0, B.v1, B.v2};
  for (int i : va)
    for (int j : vb) {
      if (i == j) return true;
      if (rings >= 2 && std::binary_search(vertex_neighbours_[i].begin(), vertex_neighbours_[i].end(), j)) return true;
    }
  return false;
}

bool ContactGeometry::share_node(int va, int vb) const {
  for (int i = vertex_offset_[va]; i < vertex_offset_[va + 1]; ++i)
    for (int j = vertex_offset_[vb]; j < vertex_offset_[vb + 1]; ++j)
      if (vertex_terms_[i].node == vertex_terms_[j].node) return true;
  return false;
}

VertexStencil ContactGeometry::stencil(const int* vertices, int count) const {
  VertexStencil s;
  for (int c = 0; c < count; ++c)
    for (int k = vertex_offset_[vertices[c]]; k < vertex_offset_[vertices[c] + 1]; ++k) s.nodes.push_back(vertex_terms_[k].node);
  std::sort(s.nodes.begin(), s.nodes.end());
  s.nodes.erase(std::unique(s.nodes.begin(), s.nodes.end()), s.nodes.end());
  const std::size_t n = s.nodes.size();
  s.weight.assign(count * n, 0.0);
  for (int c = 0; c < count; ++c)
    for (int k = vertex_offset_[vertices[c]]; k < vertex_offset_[vertices[c] + 1]; ++k) {
      const auto it = std::lower_bound(s.nodes.begin(), s.nodes.end(), vertex_terms_[k].node);
      s.weight[c * n + std::size_t(it - s.nodes.begin())] += vertex_terms_[k].weight;
    }
  return s;
}

void ContactGeometry::spread(const VertexStencil& s, const StateView& state, const double* g, const double* H,
                             std::vector<double>& f, std::vector<double>& K) {
  const int n = int(s.nodes.size());
  const int count = n ? int(s.weight.size() / n) : 0;
  // Each node's nonzero weights (vertex, weight), vertices ascending: a sheet vertex weighs
  // only its one-ring, so most (node, vertex) weights are zero, and the block loop below visits
  // only the nonzero ones, in the order of the full loop, so every sum is the same bit for bit.
  // (At the paper's size the full loop over n^2 count^2 weight pairs was a third of the
  // narrow phase.)
  constexpr int on_stack = 64;
  int offset_buf[on_stack + 1], first_buf[on_stack + 1];
  std::pair<int, double> nz_buf[4 * on_stack];
  std::vector<int> offset_heap, first_heap;
  std::vector<std::pair<int, double>> nz_heap;
  const bool small = n <= on_stack && std::size_t(n) * count <= 4 * on_stack;
  if (!small) offset_heap.resize(n + 1), first_heap.resize(n + 1), nz_heap.resize(std::size_t(n) * count);
  int* offset = small ? offset_buf : offset_heap.data();
  int* first = small ? first_buf : first_heap.data();
  std::pair<int, double>* nz = small ? nz_buf : nz_heap.data();
  offset[0] = 0;
  first[0] = 0;
  for (int a = 0; a < n; ++a) {
    offset[a + 1] = offset[a] + state.dofs(s.nodes[a]);
    first[a + 1] = first[a];
    for (int c = 0; c < count; ++c)
      if (const double w = s.weight[c * n + a]; w != 0.0) nz[first[a + 1]++] = {c, w};
  }
  const int m = offset[n];
  f.assign(m, 0.0);
  if (H) K.assign(std::size_t(m) * m, 0.0);
  for (int a = 0; a < n; ++a)
    for (int p = first[a]; p < first[a + 1]; ++p) {
      const auto [c, w] = nz[p];
      for (int i = 0; i < 3; ++i) f[offset[a] + i] += w * g[3 * c + i];
    }
  if (!H) return;
  const int hm = 3 * count;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int p = first[a]; p < first[a + 1]; ++p) {
        const auto [c, wa] = nz[p];
        for (int q = first[b]; q < first[b + 1]; ++q) {
          const double w = wa * nz[q].second;
          if (w == 0.0) continue;
          const int d = nz[q].first;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              K[std::size_t(offset[a] + i) * m + offset[b] + j] += w * H[std::size_t(3 * c + i) * hm + 3 * d + j];
        }
      }
}

}  // namespace tendril
