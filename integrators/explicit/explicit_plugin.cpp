// Registration of the "explicit" integrator.
#include <memory>

#include <tendril/plugin.hpp>

#include "explicit_integrator.hpp"

namespace {

void register_types(tendril::Registry& r) {
  r.add_integrator("explicit",
                   "explicit central-difference dynamics with lumped mass and an estimated stable step "
                   "(for comparison with newmark)",
                   tendril::explicit_dynamics::explicit_schema(), [](const tendril::IntegratorArgs& a) {
                     return std::make_unique<tendril::explicit_dynamics::ExplicitIntegrator>(
                         tendril::explicit_dynamics::read_settings(a.params));
                   });
}

}  // namespace

TENDRIL_PLUGIN("explicit", register_types)
