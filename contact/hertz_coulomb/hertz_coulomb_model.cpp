#include "hertz_coulomb_model.hpp"

#include <algorithm>
#include <cmath>

#include <tendril/error.hpp>

#include <contact_law/body_materials.hpp>
#include <contact_law/node_masses.hpp>

#include "contact_area.hpp"
#include "lag_record.hpp"
#include "segment_remap.hpp"

namespace tendril::hertz_coulomb {
namespace {

// `pairs: [filament-sheet, ...]`, or the map of switches `pairs: {sheet_sheet: false}`.
PairSelection pair_selection(const Params& p) {
  const char* switches[] = {"pairs.filament_filament", "pairs.filament_sheet", "pairs.sheet_sheet"};
  if (p.has("pairs")) {
    for (const char* k : switches)
      if (p.has(k)) throw InputError(p.where(k), "give 'pairs' either as a list of pair types or as a map of switches, not both");
    const auto& list = p.strings("pairs");
    auto listed = [&](const char* name) { return std::find(list.begin(), list.end(), name) != list.end(); };
    return {listed("filament-filament"), listed("filament-sheet"), listed("sheet-sheet")};
  }
  auto on = [&](const char* k) { return !p.has(k) || p.boolean(k); };
  return {on(switches[0]), on(switches[1]), on(switches[2])};
}

}  // namespace

HertzCoulomb::HertzCoulomb(const InteractionArgs& a) : bodies_(a.bodies), geometry_(a.bodies) {
  const Params& p = a.params;
  material_ = contact_law::body_materials(p, bodies_);  // the scene's, else the elements'
  mu_ = {p.real("friction.mu_s"), p.has("friction.mu_d") ? p.real("friction.mu_d") : 0.9 * p.real("friction.mu_s"),
         p.boolean("friction.latch_slip")};
  if (mu_.mu_d > mu_.mu_s) throw InputError(p.where("friction.mu_d"), "friction.mu_d must not exceed friction.mu_s");
  tangent_ = p.string("friction.tangent") == "exact" ? FrictionTangent::exact : FrictionTangent::lagged;
  if (p.has("damping.restitution") && p.has("damping.coefficient"))
    throw InputError(p.where("damping.coefficient"), "give either damping.restitution or damping.coefficient");
  if (p.has("damping.restitution")) damping_ = damping_restitution(p.real("damping.restitution"));
  if (p.has("damping.coefficient")) damping_ = damping_coefficient(p.real("damping.coefficient"));

  check_steps_ = p.boolean("admissibility.check");
  step_rule_.max_penetration = p.real("admissibility.max_penetration");
  step_rule_.tunnelling = p.boolean("admissibility.tunnelling");
  step_rule_.max_deepening = p.real("admissibility.max_deepening");
  barrier_start_ = p.real("deep_barrier.start");
  barrier_strength_ = p.real("deep_barrier.strength");

  selection_ = pair_selection(p);
  if (p.has("skin")) skin_ = p.real("skin");
  if (p.has("skin_max")) skin_max_ = p.real("skin_max");
  if (skin_ >= 0 && skin_max_ >= 0 && skin_max_ < skin_)
    throw InputError(p.where("skin_max"), "skin_max (" + std::to_string(skin_max_) + " m) is smaller than skin (" +
                                              std::to_string(skin_) + " m)");
  if (p.has("self_exclusion.arclength")) exclusion_arclength_ = p.real("self_exclusion.arclength");
  exclusion_rings_ = int(p.integer("self_exclusion.rings"));
  if (p.has("self_exclusion.distance")) exclusion_distance_ = p.real("self_exclusion.distance");
  build_search();
}

void HertzCoulomb::build_search() {
  CapsuleSet capsules;
  SheetSet sheets;
  double min_size = INFINITY, max_radius = 0, max_thickness = 0;
  for (const auto& s : geometry_.segments()) {
    capsules.vertices.push_back({s.v0, s.v1});
    capsules.radius.push_back(s.radius);
    capsules.body.push_back(s.body);
    capsules.s0.push_back(0);
    capsules.s1.push_back(0);
    min_size = std::min(min_size, s.radius);
    max_radius = std::max(max_radius, s.radius);
  }
  for (const auto& t : geometry_.triangles()) {
    sheets.vertices.push_back({t.v0, t.v1, t.v2});
    sheets.thickness.push_back(t.thickness);
    sheets.body.push_back(t.body);
    min_size = std::min(min_size, 0.5 * t.thickness);
    max_thickness = std::max(max_thickness, t.thickness);
  }
  const double skin = skin_ >= 0 ? skin_ : (std::isfinite(min_size) ? 0.5 * min_size : 0.0);
  const double arclength = exclusion_arclength_ >= 0 ? exclusion_arclength_ : 4 * max_radius;
  base_skin_ = skin;
  if (skin_max_ >= 0 && skin_max_ < base_skin_)
    throw Error("hertz_coulomb: skin_max (" + std::to_string(skin_max_) + " m) is smaller than the default skin, half the "
                "smallest radius or half thickness (" + std::to_string(base_skin_) + " m): give skin too, or a larger skin_max");
  if (skin_now_ < 0) skin_now_ = base_skin_;  // kept across a layout change
  search_ = std::make_unique<CandidateSearch>(std::move(capsules), std::move(sheets), selection_, skin);
  const int rings = exclusion_rings_;
  sheet_exclusion_distance_ = exclusion_distance_ >= 0 ? exclusion_distance_ : 2 * max_thickness;
  search_->set_exclusion([this, arclength](int i, int j) { return geometry_.arclength_between(i, j) < arclength; },
                         [this, rings](int i, int j) {
                           return geometry_.triangles_adjacent(i, j, rings) || sheet_reference_.excluded(i, j);
                         });
  history_segments_ = int(geometry_.segments().size());
}

std::vector<std::array<int, 2>> HertzCoulomb::segment_nodes() const {
  // A capsule's ends as nodes: a beam's contact vertex is its node (weight 1).
  std::vector<std::array<int, 2>> out;
  for (const auto& seg : geometry_.segments()) {
    int n0 = 0, n1 = 0;
    out.push_back({geometry_.vertex_terms(seg.v0, n0)[0].node, geometry_.vertex_terms(seg.v1, n1)[0].node});
  }
  return out;
}

void HertzCoulomb::on_layout_change(const LayoutChange& change, const StateView& s) {
  forget_results();
  const std::vector<std::array<int, 2>> old_nodes = segment_nodes();
  const bool restored = history_segments_ != int(old_nodes.size());  // load_history gave the new layout's keys
  for (auto& b : bodies_)
    if (b.first_node == change.body_first_node) b.num_nodes = change.body_num_nodes;
  geometry_ = ContactGeometry(bodies_);
  const int restored_segments = history_segments_;
  build_search();
  candidates_.clear();
  couplings_.clear();
  ++version_;
  if (restored) {
    if (restored_segments != history_segments_)
      throw Error("hertz_coulomb: the restored contact histories belong to a mesh of " + std::to_string(restored_segments) +
                  " capsules, the model has " + std::to_string(history_segments_));
    return;
  }
  // After a remesh the state is evaluated afresh (its reported lags are the new search's).
  reported_.clear();
  reported_q_begin_.clear();
  // Move every committed contact to the capsules its primitives became. A split capsule's
  // contact goes to the piece nearest the partner at the committed state: the history is a
  // relative position of the two material points (and their spring's anchor), which the next
  // step carries over to that piece's closest points, as it does when a contact point slides
  // within one capsule. Sheet triangles are never split (only a filament inserts nodes).
  const std::vector<std::vector<int>> pieces = remap_segments(old_nodes, segment_nodes(), change.old_num_nodes);
  geometry_.refresh(s);
  const std::vector<Vec3> x = vertex_positions(s.x);
  const auto& segs = geometry_.segments();
  const auto& tris = geometry_.triangles();
  std::map<Key, Committed> next;
  for (const auto& [key, c] : committed_) {
    const auto [type_index, a, b] = key;
    const PairType type = PairType(type_index);
    const std::vector<int> as = type == PairType::sheet_sheet ? std::vector<int>{a} : pieces[a];
    const std::vector<int> bs = type == PairType::capsule_capsule ? pieces[b] : std::vector<int>{b};
    int best_a = -1, best_b = -1;
    double best = INFINITY;
    for (int i : as)
      for (int j : bs) {
        Vec3 xv[max_pair_vertices];
        int k = 0;
        if (type == PairType::sheet_sheet) xv[k++] = x[tris[i].v0], xv[k++] = x[tris[i].v1], xv[k++] = x[tris[i].v2];
        else xv[k++] = x[segs[i].v0], xv[k++] = x[segs[i].v1];
        if (type == PairType::capsule_capsule) xv[k++] = x[segs[j].v0], xv[k++] = x[segs[j].v1];
        else xv[k++] = x[tris[j].v0], xv[k++] = x[tris[j].v1], xv[k++] = x[tris[j].v2];
        const double d = closest(type, xv).distance;
        if (d < best) best = d, best_a = i, best_b = j;
      }
    // Not found (cannot happen for insertions in place, which keep the capsules' order and
    // ends) or reordered (the search lists i < j): the anchor is dropped, the contact restarts
    // stuck where it is.
    if (best_a < 0 || (type != PairType::capsule_sheet && best_a >= best_b)) continue;
    next[{type_index, best_a, best_b}] = c;
  }
  committed_ = std::move(next);
}

std::vector<Vec3> HertzCoulomb::vertex_positions(const double* x) const {
  std::vector<Vec3> out(geometry_.num_vertices(), Vec3::Zero());
  for (int v = 0; v < geometry_.num_vertices(); ++v) {
    int count = 0;
    const NodeWeight* t = geometry_.vertex_terms(v, count);
    for (int k = 0; k < count; ++k) out[v] += t[k].weight * Vec3(x[3 * t[k].node], x[3 * t[k].node + 1], x[3 * t[k].node + 2]);
  }
  return out;
}

std::vector<Vec3> HertzCoulomb::vertex_velocities(const StateView& s) const {
  std::vector<Vec3> out;
  if (!s.v) return out;
  out.assign(geometry_.num_vertices(), Vec3::Zero());
  for (int v = 0; v < geometry_.num_vertices(); ++v) {
    int count = 0;
    const NodeWeight* t = geometry_.vertex_terms(v, count);
    for (int k = 0; k < count; ++k) out[v] += t[k].weight * Vec3(s.vel(t[k].node));
  }
  return out;
}

void HertzCoulomb::node_masses(const StateView& s) {
  const std::vector<double> node_mass = contact_law::node_masses(bodies_, s);
  vertex_mass_.assign(geometry_.num_vertices(), 0.0);
  for (int v = 0; v < geometry_.num_vertices(); ++v) {
    int count = 0;
    const NodeWeight* t = geometry_.vertex_terms(v, count);
    for (int k = 0; k < count; ++k) vertex_mass_[v] += t[k].weight * node_mass[t[k].node];
  }
}

const PairLaw& HertzCoulomb::law(PairType type, int body_a, int body_b) {
  const auto key = std::make_tuple(int(type), body_a, body_b);
  auto it = laws_.find(key);
  if (it != laws_.end()) return it->second;
  // Sizes per body: the body's largest capsule radius or thickness (a body has one).
  auto size = [&](int body, bool capsule) {
    double s = 0;
    if (capsule) {
      for (const auto& seg : geometry_.segments()) if (seg.body == body) s = std::max(s, seg.radius);
    } else {
      for (const auto& t : geometry_.triangles()) if (t.body == body) s = std::max(s, t.thickness);
    }
    return s;
  };
  const bool cap_a = type != PairType::sheet_sheet, cap_b = type == PairType::capsule_capsule;
  PairLaw pl = make_pair_law(type, material_[body_a], material_[body_b], size(body_a, cap_a), size(body_b, cap_b),
                             damping_, 1.0, mu_);
  pl.barrier = make_deep_barrier(pl.offset, std::min(pl.size_a, pl.size_b), barrier_start_, barrier_strength_);
  return laws_[key] = pl;
}

const SectionPoint* HertzCoulomb::sections_at(const Candidate& c, const StateView& s, Sections& out) const {
  if (!c.rotations) return nullptr;
  bool rotates[max_pair_vertices] = {};
  Vec3 m[max_pair_vertices];
  for (int k = 0; k < c.nv; ++k) {
    const int node = c.rotation_node[k];
    rotates[k] = node >= 0;
    m[k] = node >= 0 ? contact_law::turned_normal(s.rot(node), q_begin_.data() + 4 * node, c.lag.friction.normal)
                     : c.lag.friction.normal;
  }
  out = pair_sections(c.type, c.lag, c.radius_a, c.radius_b, rotates, m);
  return out.data();
}

void HertzCoulomb::add_rotations(const Candidate& c, const PairResult& r, const StateView& s, std::vector<double>& f,
                                 std::vector<double>* K) {
  if (!r.rotations) return;
  const VertexStencil& st = c.stencil;
  const int nn = int(st.nodes.size());
  std::vector<int> offset(nn + 1, 0);
  for (int a = 0; a < nn; ++a) offset[a + 1] = offset[a] + s.dofs(st.nodes[a]);
  const int m = offset[nn];
  auto local = [&](int node) {
    for (int a = 0; a < nn; ++a)
      if (st.nodes[a] == node) return offset[a];
    return -1;
  };
  for (int k = 0; k < c.nv; ++k) {
    if (c.rotation_node[k] < 0) continue;
    const int ok = local(c.rotation_node[k]) + 3;
    for (int i = 0; i < 3; ++i) f[ok + i] -= r.moment[3 * k + i];  // the internal force is minus the moment
    if (!K) continue;
    for (int l = 0; l < c.nv; ++l) {
      if (c.rotation_node[l] >= 0) {
        const int ol = local(c.rotation_node[l]) + 3;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) (*K)[std::size_t(ok + i) * m + ol + j] += r.K_ee(3 * k + i, 3 * l + j);
      }
      for (int b = 0; b < nn; ++b) {
        const double w = st.weight[l * nn + b];
        if (w == 0.0) continue;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            (*K)[std::size_t(ok + i) * m + offset[b] + j] += w * r.K_ex(3 * k + i, 3 * l + j);
            (*K)[std::size_t(offset[b] + i) * m + ok + j] += w * r.K_xe(3 * l + i, 3 * k + j);
          }
      }
    }
  }
}

namespace {

// The row of a candidate in index_candidates: per pair type, per first primitive (a capsule, a
// triangle for sheet-sheet).
int candidate_row(PairType type, int a, int capsules) {
  return type == PairType::capsule_capsule ? a : type == PairType::capsule_sheet ? capsules + a : 2 * capsules + a;
}

}  // namespace

void HertzCoulomb::index_candidates() {
  const int capsules = int(geometry_.segments().size());
  const int rows = 2 * capsules + int(geometry_.triangles().size());
  candidate_offset_.assign(rows + 1, 0);
  for (const Candidate& c : candidates_) ++candidate_offset_[candidate_row(c.type, c.a, capsules) + 1];
  for (int r = 0; r < rows; ++r) candidate_offset_[r + 1] += candidate_offset_[r];
  candidate_order_.resize(candidates_.size());
  std::vector<int> fill(candidate_offset_.begin(), candidate_offset_.end() - 1);
  for (int k = 0; k < int(candidates_.size()); ++k)
    candidate_order_[fill[candidate_row(candidates_[k].type, candidates_[k].a, capsules)]++] = k;
}

int HertzCoulomb::last_candidate(PairType type, int a, int b) {
  if (candidate_offset_.empty()) index_candidates();
  const int row = candidate_row(type, a, int(geometry_.segments().size()));
  for (int k = candidate_offset_[row]; k < candidate_offset_[row + 1]; ++k) {
    const Candidate& c = candidates_[candidate_order_[k]];
    if (c.b == b) return candidate_order_[k];
  }
  return -1;
}

VertexStencil HertzCoulomb::pair_stencil(PairType type, int a, int b, const int* vertices, int count, std::size_t& next) {
  // While the search only refits its trees, it lists the pairs that persist in the last step's
  // order: the one after the last found is tried first.
  const bool in_order =
      next < candidates_.size() && candidates_[next].type == type && candidates_[next].a == a && candidates_[next].b == b;
  const int k = in_order ? int(next) : last_candidate(type, a, b);
  if (k < 0 || candidates_[k].stencil.nodes.empty()) return geometry_.stencil(vertices, count);
  next = std::size_t(k) + 1;
  return std::move(candidates_[k].stencil);
}

void HertzCoulomb::begin_step(const StateView& s, const StepContext& ctx) {
  forget_results();
  // The restitution dashpot's m* from the masses at the step's beginning: a growing body gains
  // mass, and a resumed run, which has only the state it starts from, must find the same.
  if (damping_.kind == Damping::Kind::restitution) node_masses(s);
  geometry_.refresh(s);
  if (!sheet_reference_.built() && search_->selection().sheet_sheet && s.X)
    sheet_reference_ = SheetReferenceExclusion(vertex_positions(s.X), search_->sheets().vertices, search_->sheets().body,
                                               sheet_exclusion_distance_);
  if (s.q) q_begin_.assign(s.q, s.q + 4 * std::size_t(s.num_nodes));
  const std::vector<Vec3> x = vertex_positions(s.x);
  const std::vector<Vec3> vel = vertex_velocities(s);
  // (A resumed run's look at its first state uses that state's step's skin, which it reports.)
  double skin = std::max(skin_now_, retry_skin_);
  if (ctx.dt > 0) skin = std::max(skin, std::min(skin_motion_factor * step_speed_ * ctx.dt, skin_cap()));
  search_->set_skin(restore_reported_ && !ctx.opens_step && reported_skin_ > 0 ? reported_skin_ : skin);
  // A swept search: how far each vertex went in the trial that left the skin.
  std::vector<double> swept;
  if (ctx.sweep_to) {
    const std::vector<Vec3> sweep = vertex_positions(ctx.sweep_to);
    search_->search(x, x, &sweep, &sweep);
    swept.resize(x.size());
    double travel = 0;  // per coordinate, of the fastest vertex
    for (std::size_t v = 0; v < x.size(); ++v) {
      swept[v] = (sweep[v] - x[v]).norm();
      travel = std::max(travel, (sweep[v] - x[v]).cwiseAbs().maxCoeff());
    }
    // Should this step be rejected and retried, its next search covers such motion already
    // (a rejection restores the history, skin_now_ with it; this is kept until an accept).
    retry_skin_ = std::min(skin_motion_factor * travel, skin_cap());
  } else {
    search_->search(x, x);
  }
  x_begin_ = x;
  candidate_offset_.clear();  // indexed when a pair is not found in order (pair_stencil)
  std::size_t in_order = 0;
  std::vector<Candidate>& next = spare_candidates_;  // its storage is reused, not reallocated
  next.clear();
  next.reserve(search_->pairs(PairType::capsule_capsule).size() + search_->pairs(PairType::capsule_sheet).size() +
               search_->pairs(PairType::sheet_sheet).size());
  const auto& segs = geometry_.segments();
  const auto& tris = geometry_.triangles();
  for (PairType type : {PairType::capsule_capsule, PairType::capsule_sheet, PairType::sheet_sheet})
    for (const auto& [i, j] : search_->pairs(type)) {
      Candidate c{};
      c.type = type;
      c.a = i;
      c.b = j;
      c.nv = pair_vertices(type);
      int body_a, body_b;
      if (type == PairType::capsule_capsule) {
        c.vertices = {segs[i].v0, segs[i].v1, segs[j].v0, segs[j].v1};
        body_a = segs[i].body, body_b = segs[j].body;
      } else if (type == PairType::capsule_sheet) {
        c.vertices = {segs[i].v0, segs[i].v1, tris[j].v0, tris[j].v1, tris[j].v2};
        body_a = segs[i].body, body_b = tris[j].body;
      } else {
        c.vertices = {tris[i].v0, tris[i].v1, tris[i].v2, tris[j].v0, tris[j].v1, tris[j].v2};
        body_a = tris[i].body, body_b = tris[j].body;
      }
      PairLaw pl = law(type, body_a, body_b);
      Vec3 xv[max_pair_vertices], vv[max_pair_vertices];
      for (int k = 0; k < c.nv; ++k) xv[k] = x[c.vertices[k]], vv[k] = vel.empty() ? Vec3::Zero() : vel[c.vertices[k]];
      // Boxes overlap for many pairs that are far apart (a capsule across a triangle's box): in a
      // covered trial every vertex moves by at most half the skin per coordinate, so two
      // primitives approach by at most sqrt(3) skin, and a pair farther apart than offset plus
      // that cannot touch within the step. Dropped, it costs no coupling in the matrix pattern
      // (at paper size 254,451 of 311,501 candidates were such filament-sheet boxes). After a
      // swept search a vertex may lie anywhere in the box of its two positions, so each side
      // approaches by its farthest-going vertex's travel more.
      double travel = 0;
      if (!swept.empty()) {
        const int na = type == PairType::sheet_sheet ? 3 : 2;
        double ta = 0, tb = 0;
        for (int k = 0; k < c.nv; ++k) (k < na ? ta : tb) = std::max(k < na ? ta : tb, swept[c.vertices[k]]);
        travel = ta + tb;
      }
      const double reach = pl.offset + std::sqrt(3.0) * search_->skin() + travel;
      if (certainly_farther(type, xv, reach)) continue;
      const ClosestPair nearest = closest(type, xv);
      if (nearest.distance >= reach) continue;
      c.stencil = pair_stencil(type, i, j, c.vertices.data(), c.nv, in_order);
      if (damping_.kind == Damping::Kind::restitution) {
        const int na = type == PairType::sheet_sheet ? 3 : 2;
        double ma = 0, mb = 0;
        for (int k = 0; k < c.nv; ++k) (k < na ? ma : mb) += vertex_mass_[c.vertices[k]] / (k < na ? na : c.nv - na);
        pl.effective_mass = ma > 0 && mb > 0 ? ma * mb / (ma + mb) : std::max(ma, mb);
      }
      c.law = pl;
      c.lag = begin_pair_step(type, pl, xv, vel.empty() ? nullptr : vv, &nearest);
      // Beam vertices (one node with rotations) slip at their sections' surfaces.
      c.rotation_node.fill(-1);
      if (mu_.mu_s > 0 && s.q) {
        c.radius_a = type == PairType::sheet_sheet ? 0.0 : segs[i].radius;
        c.radius_b = type == PairType::capsule_capsule ? segs[j].radius : 0.0;
        for (int k = 0; k < c.nv; ++k) {
          int count = 0;
          const NodeWeight* t = geometry_.vertex_terms(c.vertices[k], count);
          if (count == 1 && t[0].weight == 1.0 && s.dofs(t[0].node) == 6) c.rotation_node[k] = t[0].node, c.rotations = true;
        }
      }
      Sections sec;
      const Vec3 xr = slip_position(c.lag, xv, c.nv, sections_at(c, s, sec));
      const auto it = committed_.find({int(type), i, j});
      c.history = it == committed_.end() ? new_contact(xr) : carry_over(it->second.history, it->second.x_rel, xr, c.lag.friction.normal);
      next.push_back(std::move(c));
    }
  uncounted_ = false;
  if (restore_reported_ && !ctx.opens_step) restore_reported(next);
  restore_reported_ = false;  // a step (a rejected one's retry too) starts with its own lags
  // The pattern changes only when the candidate set does.
  bool same = next.size() == candidates_.size();
  for (std::size_t k = 0; same && k < next.size(); ++k)
    same = next[k].type == candidates_[k].type && next[k].a == candidates_[k].a && next[k].b == candidates_[k].b;
  candidates_.swap(next);
  if (!same) {
    couplings_.clear();
    for (const auto& c : candidates_) couplings_.add(c.stencil.nodes.data(), int(c.stencil.nodes.size()));
    ++version_;
  }
}

bool HertzCoulomb::search_covers(const StateView& s) const {
  const std::vector<Vec3> x = vertex_positions(s.x);
  return search_->covers(x, x);
}

std::optional<std::string> HertzCoulomb::inadmissible(const StateView& committed, const StateView& trial) const {
  if (!check_steps_) return std::nullopt;
  const std::vector<Vec3> x0 = vertex_positions(committed.x), x1 = vertex_positions(trial.x);
  const auto& segs = geometry_.segments();
  const auto& tris = geometry_.triangles();
  static const char* names[] = {"filament-filament", "filament-sheet", "sheet-sheet"};
  for (const Candidate& c : candidates_) {
    Vec3 a[max_pair_vertices], b[max_pair_vertices];
    for (int k = 0; k < c.nv; ++k) a[k] = x0[c.vertices[k]], b[k] = x1[c.vertices[k]];
    if (pair_out_of_reach(c.type, a, b, c.law.offset)) continue;  // most candidates: nothing to refuse
    const double size_a = c.type == PairType::sheet_sheet ? tris[c.a].thickness : segs[c.a].radius;
    const double size_b = c.type == PairType::capsule_capsule ? segs[c.b].radius : tris[c.b].thickness;
    if (auto why = pair_inadmissible(c.type, a, b, c.law.offset, std::min(size_a, size_b), step_rule_))
      return std::string(names[int(c.type)]) + " pair (" + (c.type == PairType::sheet_sheet ? "triangle " : "capsule ") +
             std::to_string(c.a) + ", " + (c.type == PairType::capsule_capsule ? "capsule " : "triangle ") + std::to_string(c.b) +
             "): " + *why;
  }
  return std::nullopt;
}

void HertzCoulomb::evaluate(const StateView& s, LocalSink& sink) {
  forget_results();
  std::vector<Vec3> x = vertex_positions(s.x);
  std::vector<Vec3> vel = vertex_velocities(s);
  PairResults& kept = evaluated_.results;
  std::vector<double> f, K;
  for (int g = 0; g < int(candidates_.size()); ++g) {
    Candidate& c = candidates_[g];
    Vec3 xv[max_pair_vertices], vv[max_pair_vertices];
    for (int k = 0; k < c.nv; ++k) xv[k] = x[c.vertices[k]];
    if (pair_idle(c.type, c.law, c.lag, xv)) continue;  // adds nothing
    for (int k = 0; k < c.nv; ++k) vv[k] = vel.empty() ? Vec3::Zero() : vel[c.vertices[k]];
    Sections sec;
    PairResult r =
        evaluate_pair(c.type, c.law, c.lag, c.history, xv, vel.empty() ? nullptr : vv, tangent_, sections_at(c, s, sec));
    if (!r.active && !r.friction_evaluated) continue;
    if (!uncounted_) friction_evaluations_ += r.friction_evaluated;
    if (r.friction_evaluated) c.history = slip_latched(mu_, c.history, r.friction.slipping);
    // Internal force g = dE/dq = -(vertex force); tangent K = dg/dq = stiffness.
    const Eigen::VectorXd grad = -r.force;
    // Implicit dynamics moves the velocities with the positions (dv/dx = gamma/(beta h)): the
    // dashpot's -df/dv belongs in the tangent, or Newton converges only linearly at large steps.
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> H =
        r.stiffness + s.velocity_per_displacement * r.damping;
    ContactGeometry::spread(c.stencil, s, grad.data(), sink.request().tangent ? H.data() : nullptr, f, K);
    add_rotations(c, r, s, f, sink.request().tangent ? &K : nullptr);
    sink.add_energy(0, r.energy);
    sink.add(g, sink.request().force ? f.data() : nullptr, sink.request().tangent ? K.data() : nullptr);
    kept.add(g, std::move(r));  // (its blocks were allocated for it anyway)
  }
  evaluated_.x = std::move(x);
  evaluated_.v = std::move(vel);
  evaluated_.q.assign(s.q, s.q ? s.q + 4 * s.num_nodes : s.q);
  evaluated_.valid = true;
}

PairResult HertzCoulomb::result_of(const Candidate& c, const std::vector<Vec3>& x, const std::vector<Vec3>& vel,
                                   const StateView& s) const {
  Vec3 xv[max_pair_vertices], vv[max_pair_vertices];
  for (int k = 0; k < c.nv; ++k) xv[k] = x[c.vertices[k]];
  if (pair_idle(c.type, c.law, c.lag, xv)) return {};  // inactive, no friction: what every user skips
  for (int k = 0; k < c.nv; ++k) vv[k] = vel.empty() ? Vec3::Zero() : vel[c.vertices[k]];
  Sections sec;
  return evaluate_pair(c.type, c.law, c.lag, c.history, xv, vel.empty() ? nullptr : vv, tangent_, sections_at(c, s, sec));
}

HertzCoulomb::PairResults HertzCoulomb::results_at(const StateView& s) const {
  const std::vector<Vec3> x = vertex_positions(s.x);
  const std::vector<Vec3> vel = vertex_velocities(s);
  PairResults out;
  for (int k = 0; k < int(candidates_.size()); ++k) out.add(k, result_of(candidates_[k], x, vel, s));
  return out;
}

bool HertzCoulomb::StateResults::at(const std::vector<Vec3>& x_now, const std::vector<Vec3>& v_now, const StateView& s) const {
  return valid && x_now == x && v_now == v && std::equal(q.begin(), q.end(), s.q, s.q ? s.q + 4 * s.num_nodes : s.q);
}

const HertzCoulomb::PairResults& HertzCoulomb::results_of(const StateView& s, PairResults& computed) const {
  if (accepted_.valid && accepted_.at(vertex_positions(s.x), vertex_velocities(s), s)) return accepted_.results;
  computed = results_at(s);
  return computed;
}

void HertzCoulomb::accept_step(const StateView& s) {
  // The trial history and dissipation of the accepted state itself (not of whichever trial was
  // evaluated last), with the histories as the step's evaluations left them. Newton's last
  // evaluation is usually at this state, and its results stand: a history it latched there was
  // latched by a slip past mu_s F_n, which is past the latched limit mu_d F_n <= mu_s F_n too,
  // and a slipping contact's result does not depend on its limit (contact_law return_map).
  std::vector<Vec3> x = vertex_positions(s.x);
  std::vector<Vec3> vel = vertex_velocities(s);
  accepted_.results = evaluated_.at(x, vel, s) ? std::move(evaluated_.results) : results_at(s);
  evaluated_ = {};
  accepted_.x = std::move(x);
  accepted_.v = std::move(vel);
  accepted_.q.assign(s.q, s.q ? s.q + 4 * s.num_nodes : s.q);
  accepted_.valid = true;
  const PairResults& res = accepted_.results;
  const std::vector<Vec3>& xa = accepted_.x;
  std::map<Key, Committed> next;
  double friction = 0, damping_power = 0;
  reported_.clear();
  reported_q_begin_.clear();
  for (std::size_t i = 0; i < res.pair.size(); ++i) {
    const Candidate& c = candidates_[res.pair[i]];
    const PairResult& r = res.result[i];
    reported_.push_back({{int(c.type), c.a, c.b}, c.lag, c.history});
    if (c.rotations && reported_q_begin_.empty()) reported_q_begin_ = q_begin_;
    Vec3 xv[max_pair_vertices];
    for (int j = 0; j < c.nv; ++j) xv[j] = xa[c.vertices[j]];
    Sections sec;
    const Vec3 xs = slip_position(c.lag, xv, c.nv, sections_at(c, s, sec));
    // The stretch in the plane the force acted in (the lagged one, or the current one of the exact form).
    const Vec3 y = relative_position(c.lag, xv, c.nv);
    const Vec3 n = tangent_ == FrictionTangent::exact && y.norm() > 0 ? Vec3(y.normalized()) : c.lag.friction.normal;
    next[{int(c.type), c.a, c.b}] = {r.friction_evaluated ? contact_law::in_plane(r.friction.next, xs, n) : r.friction.next, xs};
    friction += r.friction.dissipated;
    damping_power += r.damping_power;
  }
  committed_ = std::move(next);
  step_motion_ = 0;
  for (std::size_t v = 0; v < xa.size() && v < x_begin_.size(); ++v)
    step_motion_ = std::max(step_motion_, (xa[v] - x_begin_[v]).cwiseAbs().maxCoeff());
  skin_now_ = std::clamp(std::max(skin_motion_factor * step_motion_, skin_decay * skin_now_), base_skin_, skin_cap());
  step_speed_ = s.dt > 0 ? step_motion_ / s.dt : 0.0;
  retry_skin_ = 0;
  dissipated_friction_ += friction;
  dissipated_damping_ += 0.5 * (damping_power_ + damping_power) * s.dt;
  damping_power_ = damping_power;
}

std::vector<double> HertzCoulomb::save_history() const {
  std::vector<double> h = {dissipated_friction_, dissipated_damping_, double(committed_.size())};
  for (const auto& [key, c] : committed_) {
    h.insert(h.end(), {double(std::get<0>(key)), double(std::get<1>(key)), double(std::get<2>(key))});
    contact_law::append_history(c.history, h);  // the anchor, in the law's checkpoint form
    h.insert(h.end(), {c.x_rel.x(), c.x_rel.y(), c.x_rel.z()});
  }
  h.push_back(double(history_segments_));  // the capsule count the keys refer to (a layout change follows)
  h.push_back(damping_power_);              // the dashpot's last power (its work is a trapezoidal sum)
  h.push_back(skin_now_);                   // the adapted skin of the next step
  // The counts the quantities report, and the accepted state's reporting lags.
  const auto& searches = search_->stats().type_searches;
  h.insert(h.end(), {double(friction_evaluations_), double(searches[0]), double(searches[1]), double(searches[2]), search_->skin()});
  h.push_back(double(reported_.size()));
  for (const ReportedPair& r : reported_) {
    h.insert(h.end(), {double(std::get<0>(r.key)), double(std::get<1>(r.key)), double(std::get<2>(r.key))});
    append_lag(r.lag, h);
    contact_law::append_history(r.history, h);
  }
  h.push_back(double(reported_q_begin_.size()));
  h.insert(h.end(), reported_q_begin_.begin(), reported_q_begin_.end());
  h.push_back(step_speed_);
  return h;
}

void HertzCoulomb::restore_reported(std::vector<Candidate>& candidates) {
  std::map<Key, const ReportedPair*> by_key;
  for (const ReportedPair& r : reported_) by_key[r.key] = &r;
  for (Candidate& c : candidates) {
    const auto it = by_key.find({int(c.type), c.a, c.b});
    if (it == by_key.end()) continue;
    c.lag = it->second->lag;
    c.history = it->second->history;
  }
  // (Only a full set: sections_at reads it by node.)
  if (!reported_q_begin_.empty() && reported_q_begin_.size() == q_begin_.size()) q_begin_ = reported_q_begin_;
  search_->restore_type_searches(restored_searches_);
  uncounted_ = true;  // until the next step begins
}

void HertzCoulomb::load_history(const std::vector<double>& h) {
  forget_results();
  committed_.clear();
  if (h.empty()) {
    dissipated_friction_ = dissipated_damping_ = damping_power_ = 0;
    skin_now_ = base_skin_;
    step_speed_ = 0;
    history_segments_ = int(geometry_.segments().size());
    reported_.clear();
    reported_q_begin_.clear();
    restore_reported_ = false;
    return;
  }
  constexpr int per_contact = 3 + contact_law::history_values + 3;  // key, anchor, relative position
  const std::size_t n = contact_law::history_count(h, 2, per_contact, "hertz_coulomb");
  dissipated_friction_ = h[0];
  dissipated_damping_ = h[1];
  for (std::size_t k = 0, o = 3; k < n; ++k, o += per_contact) {
    Committed c;
    c.history = contact_law::read_history(h.data() + o + 3);
    const std::size_t x = o + 3 + contact_law::history_values;
    c.x_rel = Vec3(h[x], h[x + 1], h[x + 2]);
    committed_[{int(h[o]), int(h[o + 1]), int(h[o + 2])}] = c;
  }
  const std::size_t end = 3 + n * per_contact;
  history_segments_ = h.size() > end ? int(h[end]) : int(geometry_.segments().size());
  damping_power_ = h.size() > end + 1 ? h[end + 1] : 0.0;  // absent in checkpoints written before it
  skin_now_ = h.size() > end + 2 ? h[end + 2] : base_skin_;
  reported_.clear();
  reported_q_begin_.clear();
  step_speed_ = 0;
  std::size_t o = end + 3;
  if (h.size() < o + 6) return;  // a checkpoint written before the reporting lags
  // A counter of work done: a resumed run continues it, a rejected step's restore keeps its trials.
  friction_evaluations_ = std::max(friction_evaluations_, contact_law::history_counter(h[o]));
  restored_searches_ = {contact_law::history_counter(h[o + 1]), contact_law::history_counter(h[o + 2]),
                        contact_law::history_counter(h[o + 3])};
  reported_skin_ = h[o + 4];
  constexpr std::size_t per_pair = 3 + lag_values + contact_law::history_values;
  const std::size_t reported = contact_law::history_count(h, o + 5, per_pair, "hertz_coulomb");
  o += 6;
  for (std::size_t k = 0; k < reported; ++k, o += per_pair)
    reported_.push_back({{int(h[o]), int(h[o + 1]), int(h[o + 2])}, read_lag(h.data() + o + 3),
                         contact_law::read_history(h.data() + o + 3 + lag_values)});
  const std::size_t q = contact_law::history_count(h, o++, 1, "hertz_coulomb");
  reported_q_begin_.assign(h.begin() + std::ptrdiff_t(o), h.begin() + std::ptrdiff_t(o + q));
  o += q;
  step_speed_ = h.size() > o ? h[o] : 0.0;  // absent in checkpoints written before it
  restore_reported_ = true;
}

std::vector<std::pair<std::string, double>> HertzCoulomb::quantities(const StateView& s) const {
  double active[3] = {0, 0, 0}, stick = 0, slip = 0, energy = 0;
  PairResults computed;
  const PairResults& res = results_of(s, computed);
  for (std::size_t i = 0; i < res.pair.size(); ++i) {
    const PairResult& r = res.result[i];
    if (r.active) {
      active[int(candidates_[res.pair[i]].type)] += 1;
      energy += r.energy;
    }
    if (r.friction_evaluated) (r.friction.slipping ? slip : stick) += 1;
  }
  const auto& st = search_->stats();
  std::vector<std::pair<std::string, double>> out = {{"contacts_filament_filament", active[0]},
          {"contacts_filament_sheet", active[1]},
          {"contacts_sheet_sheet", active[2]},
          {"stick", stick},
          {"slip", slip},
          {"contact_energy", energy},
          {"dissipated_friction", dissipated_friction_},
          {"dissipated_damping", dissipated_damping_},
          {"friction_evaluations", double(friction_evaluations_)},
          {"searches_filament_filament", double(st.type_searches[0])},
          {"searches_filament_sheet", double(st.type_searches[1])},
          {"searches_sheet_sheet", double(st.type_searches[2])},
          {"contact_skin", search_->skin()}};
  // The paper's Omega_c / Omega per sheet, named self_contact_fraction.<body> so analyses can
  // find it; only where sheet self-contact is searched (elsewhere it is unknown, not zero).
  if (search_->selection().sheet_sheet) {
    CandidatePairs touching;
    for (std::size_t i = 0; i < res.pair.size(); ++i) {
      const Candidate& c = candidates_[res.pair[i]];
      if (c.type == PairType::sheet_sheet && res.result[i].active) touching.push_back({c.a, c.b});
    }
    const std::vector<double> fraction =
        self_contact_area_fraction(search_->sheets(), vertex_positions(s.x), touching, int(bodies_.size()));
    std::vector<bool> is_sheet(bodies_.size(), false);
    for (const auto& t : geometry_.triangles()) is_sheet[t.body] = true;
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      if (is_sheet[b]) out.push_back({"self_contact_fraction." + bodies_[b].name, fraction[b]});
  }
  return out;
}

std::vector<ContactRecord> HertzCoulomb::contacts(const StateView& s) const {
  std::vector<ContactRecord> out;
  const auto& segs = geometry_.segments();
  const auto& tris = geometry_.triangles();
  PairResults computed;
  const PairResults& res = results_of(s, computed);
  for (std::size_t i = 0; i < res.pair.size(); ++i) {
    const Candidate& c = candidates_[res.pair[i]];
    const PairResult& result = res.result[i];
    if (!result.active) continue;
    ContactRecord r;
    r.body_a = c.type == PairType::sheet_sheet ? tris[c.a].body : segs[c.a].body;
    r.body_b = c.type == PairType::capsule_capsule ? segs[c.b].body : tris[c.b].body;
    r.primitive_a = c.a;
    r.primitive_b = c.b;
    for (int k = 0; k < 3; ++k) {
      r.point[k] = result.point[k];
      r.normal[k] = -result.normal[k];  // from a towards b
      r.tangential_force[k] = result.friction.force[k];
    }
    r.gap = -result.delta;
    r.normal_force = result.normal_force;
    r.slipping = result.friction.slipping;
    r.kind = int(c.type);  // 0 filament-filament, 1 filament-sheet, 2 sheet-sheet
    out.push_back(r);
  }
  return out;
}

}  // namespace tendril::hertz_coulomb
