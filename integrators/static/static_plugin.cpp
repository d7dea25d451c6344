// Registration of the "static" integrator.
#include <memory>

#include <tendril/plugin.hpp>

#include "settings.hpp"
#include "static_integrator.hpp"

namespace {

void register_types(tendril::Registry& r) {
  r.add_integrator("static",
                   "equilibrium path in pseudo-time t (load factor) by Newton: load, displacement "
                   "or arc-length control, line search, adaptive increments",
                   tendril::statics::static_schema(), [](const tendril::IntegratorArgs& a) {
                     return std::make_unique<tendril::statics::StaticIntegrator>(
                         tendril::statics::read_settings(a.params));
                   });
}

}  // namespace

TENDRIL_PLUGIN("static", register_types)
