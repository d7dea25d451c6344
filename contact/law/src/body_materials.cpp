#include "contact_law/body_materials.hpp"

#include <cmath>

#include <tendril/error.hpp>

namespace tendril::contact_law {
namespace {

std::vector<double> values_per_body(const Params& p, const std::string& key, std::size_t bodies) {
  const std::vector<double>& v = p.reals(key);
  if (v.size() == 1) return std::vector<double>(bodies, v[0]);
  if (v.size() != bodies)
    throw InputError(p.where(key), "'" + key + "' needs one value, or one per body (" + std::to_string(bodies) + ")");
  return v;
}

}  // namespace

std::vector<Elastic> body_materials(const Params& p, const std::vector<BodyRef>& bodies, const std::string& E_key,
                                    const std::string& nu_key) {
  std::vector<Elastic> out;
  const auto nu = values_per_body(p, nu_key, bodies.size());
  if (p.has(E_key)) {
    const auto E = values_per_body(p, E_key, bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b) out.push_back({E[b], nu[b]});
    return out;
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const ContactMaterial m = bodies[b].element ? bodies[b].element->contact_material() : ContactMaterial{};
    if (!(m.E > 0))
      throw InputError(p.origin(), "body '" + bodies[b].name +
                                       "' has no contact material (its element gives no Young's modulus): give '" + E_key + "'");
    out.push_back({m.E, std::isnan(m.nu) ? nu[b] : m.nu});
  }
  return out;
}

}  // namespace tendril::contact_law
