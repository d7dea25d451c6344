// The step's candidate search: it finds every pair within the skin, a covered trial state has
// no contact outside the candidates (checked by the exact distance of all pairs), a swept
// search covers the trial that left the skin, only the pair types asked for are searched, and
// the tree is refit while it stays tight.
#include <cmath>
#include <random>
#include <array>
#include <set>

#include <gtest/gtest.h>

#include "candidate_search.hpp"
#include "self_exclusion.hpp"
#include "pair_contact.hpp"

namespace hc = tendril::hertz_coulomb;
using hc::PairType;
using hc::Vec3;

namespace {

struct Scene {
  hc::CapsuleSet capsules;
  hc::SheetSet sheets;
  std::vector<Vec3> cp, sp;
};

// A wavy ring of 80 capsules (r = 0.05) that crosses itself in projection, hovering over a
// wavy sheet of 2 x 12 x 12 triangles (h = 0.04).
Scene make_scene() {
  Scene s;
  const int n = 80;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    s.cp.push_back(Vec3(std::cos(a) + 0.3 * std::cos(3 * a), std::sin(a) - 0.3 * std::sin(3 * a),
                        0.15 + 0.06 * std::sin(5 * a)));
  }
  double L = 0;
  for (int i = 0; i < n; ++i) {
    const double len = (s.cp[(i + 1) % n] - s.cp[i]).norm();
    s.capsules.vertices.push_back({i, (i + 1) % n});
    s.capsules.radius.push_back(0.05);
    s.capsules.body.push_back(0);
    s.capsules.s0.push_back(L);
    s.capsules.s1.push_back(L + len);
    L += len;
  }
  s.capsules.ring_length = {L};
  s.capsules.exclusion_arclength = 0.2;
  const int m = 12;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= m; ++j) {
      const double x = -1.5 + 3.0 * i / m, y = -1.5 + 3.0 * j / m;
      s.sp.push_back(Vec3(x, y, 0.05 * std::sin(2 * x) * std::cos(3 * y)));
    }
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const int v = i * (m + 1) + j;
      s.sheets.vertices.push_back({v, v + m + 1, v + 1});
      s.sheets.vertices.push_back({v + 1, v + m + 1, v + m + 2});
      for (int k = 0; k < 2; ++k) {
        s.sheets.thickness.push_back(0.04);
        s.sheets.body.push_back(0);
      }
    }
  return s;
}

// All pairs of a type (outside the exclusion) whose gap is below `gap`, by exact distances.
std::set<std::pair<int, int>> close_pairs(const Scene& s, const std::vector<Vec3>& cp, const std::vector<Vec3>& sp,
                                          PairType type, double gap) {
  std::set<std::pair<int, int>> out;
  const hc::FilamentExclusion fe(
      [&] {
        std::vector<hc::FilamentExclusion::Segment> v;
        for (std::size_t i = 0; i < s.capsules.vertices.size(); ++i)
          v.push_back({s.capsules.body[i], s.capsules.s0[i], s.capsules.s1[i]});
        return v;
      }(),
      s.capsules.ring_length, s.capsules.exclusion_arclength);
  const int nc = int(s.capsules.vertices.size()), nt = int(s.sheets.vertices.size());
  auto cap = [&](int i, int k) { return cp[s.capsules.vertices[i][k]]; };
  auto tri = [&](int i, int k) { return sp[s.sheets.vertices[i][k]]; };
  if (type == PairType::capsule_capsule)
    for (int i = 0; i < nc; ++i)
      for (int j = i + 1; j < nc; ++j) {
        if (fe.excluded(i, j)) continue;
        const Vec3 x[4] = {cap(i, 0), cap(i, 1), cap(j, 0), cap(j, 1)};
        if (hc::closest(type, x).distance - 0.1 < gap) out.insert({i, j});
      }
  if (type == PairType::capsule_sheet)
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < nt; ++j) {
        const Vec3 x[5] = {cap(i, 0), cap(i, 1), tri(j, 0), tri(j, 1), tri(j, 2)};
        if (hc::closest(type, x).distance - 0.07 < gap) out.insert({i, j});
      }
  return out;
}

std::set<std::pair<int, int>> as_set(const hc::CandidatePairs& p) { return {p.begin(), p.end()}; }

bool includes(const std::set<std::pair<int, int>>& big, const std::set<std::pair<int, int>>& small) {
  return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

}  // namespace

TEST(CandidateSearch, FindsEveryPairWithinTheSkin) {
  Scene s = make_scene();
  const double skin = 0.05;
  hc::CandidateSearch search(s.capsules, s.sheets, {}, skin);
  search.search(s.cp, s.sp);
  for (PairType t : {PairType::capsule_capsule, PairType::capsule_sheet}) {
    const auto within = close_pairs(s, s.cp, s.sp, t, skin);
    EXPECT_GT(within.size(), 5u) << int(t);  // not vacuous
    EXPECT_TRUE(includes(as_set(search.pairs(t)), within)) << int(t);
  }
}

TEST(CandidateSearch, CoveredTrialsHaveNoContactOutsideTheCandidates) {
  Scene s = make_scene();
  const double skin = 0.05;
  hc::CandidateSearch search(s.capsules, s.sheets, {}, skin);
  search.search(s.cp, s.sp);
  std::mt19937 rng(1);
  int covered = 0, redone = 0;
  for (double amplitude : {0.005, 0.01, 0.05, 0.1}) {
    std::normal_distribution<double> d(0, amplitude);
    std::vector<Vec3> cp = s.cp, sp = s.sp;
    for (Vec3& p : cp) p += Vec3(d(rng), d(rng), d(rng) - amplitude);  // and towards the sheet
    for (Vec3& p : sp) p += Vec3(d(rng), d(rng), d(rng));
    if (!search.covers(cp, sp)) {
      ++redone;
      hc::CandidateSearch swept(s.capsules, s.sheets, {}, skin);
      swept.search(s.cp, s.sp, &cp, &sp);
      EXPECT_TRUE(swept.covers(cp, sp));
      for (PairType t : {PairType::capsule_capsule, PairType::capsule_sheet})
        EXPECT_TRUE(includes(as_set(swept.pairs(t)), close_pairs(s, cp, sp, t, 0.0))) << amplitude;
      continue;
    }
    ++covered;
    for (PairType t : {PairType::capsule_capsule, PairType::capsule_sheet})
      EXPECT_TRUE(includes(as_set(search.pairs(t)), close_pairs(s, cp, sp, t, 0.0))) << amplitude;
  }
  EXPECT_GT(covered, 0);
  EXPECT_GT(redone, 0);
}

TEST(CandidateSearch, OnlyTheRequestedPairTypesAreSearched) {
  Scene s = make_scene();
  hc::CandidateSearch search(s.capsules, s.sheets, {true, true, false}, 0.05);
  search.search(s.cp, s.sp);
  search.search(s.cp, s.sp);
  EXPECT_EQ(search.stats().type_searches[int(PairType::sheet_sheet)], 0u);
  EXPECT_EQ(search.stats().box_tests[int(PairType::sheet_sheet)], 0u);
  EXPECT_TRUE(search.pairs(PairType::sheet_sheet).empty());
  EXPECT_EQ(search.stats().type_searches[int(PairType::capsule_capsule)], 2u);
  // And with sheet-sheet asked for, its pairs are those of triangles not sharing a vertex.
  hc::CandidateSearch all(s.capsules, s.sheets, {}, 0.05);
  all.search(s.cp, s.sp);
  EXPECT_EQ(all.stats().type_searches[int(PairType::sheet_sheet)], 1u);
  for (const auto& [i, j] : all.pairs(PairType::sheet_sheet))
    for (int u : s.sheets.vertices[i])
      for (int v : s.sheets.vertices[j]) EXPECT_NE(u, v);
}

TEST(CandidateSearch, RefitsWhileTightAndRebuildsWhenLoose) {
  Scene s = make_scene();
  hc::CandidateSearch search(s.capsules, s.sheets, {}, 0.05);
  search.search(s.cp, s.sp);
  std::vector<Vec3> cp = s.cp;
  for (Vec3& p : cp) p.z() += 0.01;
  search.search(cp, s.sp);
  EXPECT_EQ(search.stats().builds, 1u);
  EXPECT_EQ(search.stats().refits, 1u);
  // The ring stretched to three times its size: the refit boxes would be loose.
  for (Vec3& p : cp) p = 3.0 * p;
  search.search(cp, s.sp);
  EXPECT_EQ(search.stats().builds, 2u);
  EXPECT_EQ(as_set(search.pairs(PairType::capsule_capsule)).size(), search.pairs(PairType::capsule_capsule).size());
}

TEST(CandidateSearch, CallerExclusionReplacesTheBuiltInOne) {
  Scene s = make_scene();
  hc::CandidateSearch search(s.capsules, s.sheets, {true, false, true}, 0.05);
  // Exclude nothing among capsules: neighbours along the ring (overlapping at their joints)
  // become candidates; exclude every triangle pair.
  search.set_exclusion([](int, int) { return false; }, [](int, int) { return true; });
  search.search(s.cp, s.sp);
  const auto pairs = as_set(search.pairs(PairType::capsule_capsule));
  for (int i = 0; i < 80; ++i) EXPECT_TRUE(pairs.count({std::min(i, (i + 1) % 80), std::max(i, (i + 1) % 80)})) << i;
  EXPECT_TRUE(search.pairs(PairType::sheet_sheet).empty());
}

// SheetReferenceExclusion: two parallel unit triangles one above the other at distance 1 (the
// closest points are the faces', exactly 1 apart) are excluded from self contact when the
// exclusion distance exceeds 1 and not below it, and never when they are on different sheets.
TEST(SheetReferenceExclusion, ExcludesTrianglesOfOneSheetCloserThanTheDistanceInTheReference) {
  using tendril::hertz_coulomb::SheetReferenceExclusion;
  using tendril::hertz_coulomb::Vec3;
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  const std::vector<std::array<int, 3>> triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  for (double d : {0.99, 1.01, 3.99}) {
    const SheetReferenceExclusion one(points, triangles, {0, 0, 0}, d);
    EXPECT_EQ(one.excluded(0, 1), d > 1) << d;
    EXPECT_EQ(one.excluded(1, 0), d > 1) << d;
    EXPECT_FALSE(one.excluded(0, 2)) << d;  // 4 apart (edge to vertex)
    EXPECT_EQ(one.pairs(), d > 1 ? 1u : 0u) << d;
    const SheetReferenceExclusion two(points, triangles, {0, 1, 0}, d);
    EXPECT_FALSE(two.excluded(0, 1)) << d;
  }
  const SheetReferenceExclusion wide(points, triangles, {0, 0, 0}, 4.01);
  EXPECT_TRUE(wide.excluded(0, 2));
}
