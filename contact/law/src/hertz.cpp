#include "contact_law/hertz.hpp"

#include <cmath>

namespace tendril::contact_law {

double effective_modulus(const Elastic& a, const Elastic& b) {
  return 1.0 / ((1.0 - a.nu * a.nu) / a.E + (1.0 - b.nu * b.nu) / b.E);
}

double effective_shear_modulus(const Elastic& a, const Elastic& b) {
  const double ga = a.E / (2.0 * (1.0 + a.nu)), gb = b.E / (2.0 * (1.0 + b.nu));
  return 1.0 / ((2.0 - a.nu) / ga + (2.0 - b.nu) / gb);
}

double hertz_constant(double effective_modulus, double effective_radius) {
  return 4.0 / 3.0 * effective_modulus * std::sqrt(effective_radius);
}

HertzResponse hertz(double k, double delta) {
  if (!(delta > 0)) return {};
  const double root = std::sqrt(delta);
  return {0.4 * k * delta * delta * root, k * delta * root, 1.5 * k * root};
}

double contact_radius(double effective_radius, double delta) {
  return delta > 0 ? std::sqrt(effective_radius * delta) : 0.0;
}

double mindlin_tangential_stiffness(double effective_shear_modulus, double effective_radius, double delta) {
  return 8.0 * effective_shear_modulus * contact_radius(effective_radius, delta);
}

}  // namespace tendril::contact_law
