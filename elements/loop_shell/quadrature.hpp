#pragma once
// Symmetric Gauss rules on the parameter triangle {v, w >= 0, v + w <= 1} (area 1/2):
// 1 point (degree 1), 3 points (degree 2), 6 points (degree 4; Dunavant 1985).
#include <vector>

namespace tendril::loop_shell {

struct QuadraturePoint { double v, w, weight; };  // weights sum to 1/2

// Throws std::invalid_argument for counts other than 1, 3, 6.
std::vector<QuadraturePoint> triangle_rule(int points);

}  // namespace tendril::loop_shell
