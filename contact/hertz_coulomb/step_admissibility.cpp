#include "step_admissibility.hpp"

#include <algorithm>
#include <cstdio>

#include "ccd.hpp"
#include "pair_contact.hpp"

namespace tendril::hertz_coulomb {
namespace {

CcdPair ccd_pair(PairType type) {
  switch (type) {
    case PairType::capsule_capsule: return CcdPair::segment_segment;
    case PairType::capsule_sheet: return CcdPair::segment_triangle;
    case PairType::sheet_sheet: return CcdPair::triangle_triangle;
  }
  return CcdPair::segment_segment;
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

std::optional<std::string> pair_inadmissible(PairType type, const Vec3* x0, const Vec3* x1, double offset, double min_size,
                                             const StepRule& rule) {
  const CcdPair pair = ccd_pair(type);
  const double allowed = rule.max_penetration * min_size, deepening = rule.max_deepening * min_size;
  const double d0 = pair_distance(pair, x0), d1 = pair_distance(pair, x1);
  const double delta0 = offset - d0, delta1 = offset - d1;
  const double deepest = std::max(allowed, delta0 + deepening);
  if (delta1 > deepest)
    return "overlap " + number(delta1) + " exceeds " +
           (delta0 + deepening > allowed ? "the step's starting overlap " + number(delta0) + " + " +
                                               number(rule.max_deepening) + " min(r, h)"
                                         : number(rule.max_penetration) + " min(r, h) = " + number(allowed));
  if (!rule.tunnelling) return std::nullopt;
  // Deeper than allowed at the start: the distance may not halve within the step.
  const double threshold = delta0 < allowed ? offset - deepest : 0.5 * d0;
  if (!(threshold > 0)) return std::nullopt;  // centre lines or middle surfaces already meet: no direction to tell
  if (const auto t = first_approach(pair, x0, x1, threshold))
    return "the primitives come to distance " + number(threshold) + " (overlap " + number(offset - threshold) +
           ") at " + number(*t) + " of the step: passing through, or deeper than allowed in between";
  return std::nullopt;
}

bool pair_out_of_reach(PairType type, const Vec3* x0, const Vec3* x1, double offset) {
  double motion = 0;
  for (int k = 0; k < pair_vertices(type); ++k) motion = std::max(motion, (x1[k] - x0[k]).norm());
  return distance_lower_bound(type, x0) > offset + 2 * motion;
}

}  // namespace tendril::hertz_coulomb
