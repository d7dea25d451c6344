#include "hertz.hpp"

#include <cmath>
#include <stdexcept>

namespace tendril::hertz_coulomb {

double effective_radius(PairType type, double size_a, double size_b) {
  switch (type) {
    case PairType::capsule_capsule:
      return std::sqrt(size_a * size_b);
    case PairType::capsule_sheet:
      return size_a;
    case PairType::sheet_sheet:
      return 0.5 * std::sqrt(size_a * size_b);
  }
  throw std::logic_error("effective_radius: unknown pair type");
}

}  // namespace tendril::hertz_coulomb
