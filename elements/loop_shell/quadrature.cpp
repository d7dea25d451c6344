#include "quadrature.hpp"

#include <stdexcept>
#include <string>

namespace tendril::loop_shell {

std::vector<QuadraturePoint> triangle_rule(int points) {
  switch (points) {
    case 1: return {{1.0 / 3.0, 1.0 / 3.0, 0.5}};
    case 3: return {{1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0}, {2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0},
                    {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0}};
    case 6: {
      const double a = 0.445948490915965, wa = 0.223381589678011 / 2;
      const double b = 0.091576213509771, wb = 0.109951743655322 / 2;
      return {{a, a, wa}, {1 - 2 * a, a, wa}, {a, 1 - 2 * a, wa},
              {b, b, wb}, {1 - 2 * b, b, wb}, {b, 1 - 2 * b, wb}};
    }
    default: throw std::invalid_argument("triangle rule with " + std::to_string(points) + " points: use 1, 3 or 6");
  }
}

}  // namespace tendril::loop_shell
