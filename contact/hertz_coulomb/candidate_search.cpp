#include "candidate_search.hpp"

#include <algorithm>

#include <stdexcept>

namespace tendril::hertz_coulomb {
namespace {

std::vector<FilamentExclusion::Segment> filament_segments(const CapsuleSet& c) {
  std::vector<FilamentExclusion::Segment> s(c.vertices.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = {c.body[i], c.s0[i], c.s1[i]};
  return s;
}
std::vector<SheetExclusion::Triangle> sheet_triangles(const SheetSet& t) {
  std::vector<SheetExclusion::Triangle> s(t.vertices.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = {t.body[i], t.vertices[i]};
  return s;
}
double surface(const Aabb& b) {
  const Eigen::Vector3d e = (b.hi - b.lo).cwiseMax(0.0);
  return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
}
bool inside(const Aabb& b, const Vec3& p, double margin) {
  return (p.array() >= b.lo.array() - margin).all() && (p.array() <= b.hi.array() + margin).all();
}

}  // namespace

CandidateSearch::CandidateSearch(CapsuleSet capsules, SheetSet sheets, PairSelection selection, double skin)
    : capsules_(std::move(capsules)),
      sheets_(std::move(sheets)),
      selection_(selection),
      skin_(skin),
      filament_exclusion_(filament_segments(capsules_), capsules_.ring_length, capsules_.exclusion_arclength),
      sheet_exclusion_(sheet_triangles(sheets_)) {
  if (!(skin_ >= 0)) throw std::invalid_argument("candidate search: the skin must be >= 0");
  const std::size_t nc = capsules_.vertices.size(), nt = sheets_.vertices.size();
  if (capsules_.radius.size() != nc || capsules_.body.size() != nc || capsules_.s0.size() != nc ||
      capsules_.s1.size() != nc || sheets_.thickness.size() != nt || sheets_.body.size() != nt)
    throw std::invalid_argument("candidate search: per-primitive arrays of different lengths");
  const bool need_capsules = selection_.capsule_capsule || selection_.capsule_sheet;
  const bool need_sheets = selection_.sheet_sheet || selection_.capsule_sheet;
  if (need_capsules)
    for (const auto& c : capsules_.vertices)
      for (int v : c) {
        if (v >= int(capsule_point_used_.size())) capsule_point_used_.resize(v + 1, 0);
        capsule_point_used_[v] = 1;
      }
  if (need_sheets)
    for (const auto& t : sheets_.vertices)
      for (int v : t) {
        if (v >= int(sheet_point_used_.size())) sheet_point_used_.resize(v + 1, 0);
        sheet_point_used_[v] = 1;
      }
}

void CandidateSearch::set_skin(double skin) {
  if (!(skin >= 0)) throw std::invalid_argument("candidate search: the skin must be >= 0");
  skin_ = skin;
}

void CandidateSearch::set_exclusion(PairFilter capsules_excluded, PairFilter triangles_excluded) {
  capsules_excluded_ = std::move(capsules_excluded);
  triangles_excluded_ = std::move(triangles_excluded);
}

double CandidateSearch::looseness(const std::vector<Aabb>& boxes) {
  double a = 0;
  for (const Aabb& b : boxes) a += surface(b);
  return a;
}

void CandidateSearch::boxes(const std::vector<Vec3>& cp, const std::vector<Vec3>& sp, const std::vector<Vec3>* scp,
                            const std::vector<Vec3>* ssp) {
  const std::size_t nc = capsules_.vertices.size(), nt = sheets_.vertices.size();
  auto point_boxes = [](const std::vector<Vec3>& p, const std::vector<Vec3>* sweep, const std::vector<char>& used,
                        std::vector<Aabb>& out) {
    out.assign(used.size(), Aabb{});
    for (std::size_t v = 0; v < used.size(); ++v) {
      if (!used[v]) continue;
      out[v].grow(p[v]);
      if (sweep) out[v].grow((*sweep)[v]);
    }
  };
  point_boxes(cp, scp, capsule_point_used_, capsule_point_box_);
  point_boxes(sp, ssp, sheet_point_used_, sheet_point_box_);
  capsule_core_.assign(nc, Aabb{});
  capsule_boxes_.resize(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    for (int v : capsules_.vertices[i]) {
      capsule_core_[i].grow(cp[v]);
      if (scp) capsule_core_[i].grow((*scp)[v]);
    }
    capsule_boxes_[i] = capsule_core_[i];
    capsule_boxes_[i].inflate(capsules_.radius[i] + 0.5 * skin_);
  }
  sheet_core_.assign(nt, Aabb{});
  sheet_boxes_.resize(nt);
  for (std::size_t i = 0; i < nt; ++i) {
    for (int v : sheets_.vertices[i]) {
      sheet_core_[i].grow(sp[v]);
      if (ssp) sheet_core_[i].grow((*ssp)[v]);
    }
    sheet_boxes_[i] = sheet_core_[i];
    sheet_boxes_[i].inflate(0.5 * sheets_.thickness[i] + 0.5 * skin_);
  }
}

void CandidateSearch::search(const std::vector<Vec3>& cp, const std::vector<Vec3>& sp, const std::vector<Vec3>* scp,
                             const std::vector<Vec3>* ssp) {
  boxes(cp, sp, scp, ssp);
  ++stats_.searches;
  const bool need_capsules = selection_.capsule_capsule || selection_.capsule_sheet;
  const bool need_sheets = selection_.sheet_sheet || selection_.capsule_sheet;
  // Refit while the tree stays tight; rebuild when its boxes have grown to twice their area
  // at the last build (large motion since, e.g. a growing filament).
  bool rebuild = !built_;
  if (built_) {
    if (need_capsules) capsule_tree_.refit(capsule_boxes_);
    if (need_sheets) sheet_tree_.refit(sheet_boxes_);
    rebuild = looseness(capsule_boxes_) > 2 * capsule_area_at_build_ + 1e-300 ||
              looseness(sheet_boxes_) > 2 * sheet_area_at_build_ + 1e-300;
    if (!rebuild) ++stats_.refits;
  }
  if (rebuild) {
    if (need_capsules) capsule_tree_.build(capsule_boxes_);
    if (need_sheets) sheet_tree_.build(sheet_boxes_);
    capsule_area_at_build_ = looseness(capsule_boxes_);
    sheet_area_at_build_ = looseness(sheet_boxes_);
    built_ = true;
    ++stats_.builds;
  }
  for (auto& p : pairs_) p.clear();
  if (selection_.capsule_capsule && !capsule_tree_.empty()) {
    capsule_tree_.self_pairs([this](int i, int j) {
                               return capsules_excluded_ ? !capsules_excluded_(i, j) : !filament_exclusion_.excluded(i, j);
                             },
                             pairs_[int(PairType::capsule_capsule)]);
    ++stats_.type_searches[int(PairType::capsule_capsule)];
    stats_.box_tests[int(PairType::capsule_capsule)] += capsule_tree_.last_box_tests();
  }
  if (selection_.capsule_sheet && !capsule_tree_.empty() && !sheet_tree_.empty()) {
    capsule_tree_.pairs_with(sheet_tree_, {}, pairs_[int(PairType::capsule_sheet)]);
    ++stats_.type_searches[int(PairType::capsule_sheet)];
    stats_.box_tests[int(PairType::capsule_sheet)] += capsule_tree_.last_box_tests();
  }
  if (selection_.sheet_sheet && !sheet_tree_.empty()) {
    sheet_tree_.self_pairs([this](int i, int j) {
                             return triangles_excluded_ ? !triangles_excluded_(i, j) : !sheet_exclusion_.excluded(i, j);
                           },
                           pairs_[int(PairType::sheet_sheet)]);
    ++stats_.type_searches[int(PairType::sheet_sheet)];
    stats_.box_tests[int(PairType::sheet_sheet)] += sheet_tree_.last_box_tests();
  }
  // The trees list pairs in the order of their nodes, which depends on when they were last
  // built; sorted, the candidates (and the sums over them) are the same whether the tree was
  // refitted since the run began or built afresh on a resume.
  for (auto& p : pairs_) std::sort(p.begin(), p.end());
}

bool CandidateSearch::covers(const std::vector<Vec3>& cp, const std::vector<Vec3>& sp) const {
  // Per point, not per primitive: within its primitive's core box a vertex could travel the
  // primitive's length, and the far-candidate bound (sqrt(3) skin) would not hold.
  const double m = 0.5 * skin_;
  for (std::size_t v = 0; v < capsule_point_box_.size(); ++v)
    if (capsule_point_used_[v] && !inside(capsule_point_box_[v], cp[v], m)) return false;
  for (std::size_t v = 0; v < sheet_point_box_.size(); ++v)
    if (sheet_point_used_[v] && !inside(sheet_point_box_[v], sp[v], m)) return false;
  return true;
}

}  // namespace tendril::hertz_coulomb
