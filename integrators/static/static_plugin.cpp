// Registration of the "static" integrator.
#include <memory>

#include <tendril/factory_context.hpp>
#include <tendril/plugin.hpp>

#include "control_dof.hpp"
#include "settings.hpp"
#include "static_integrator.hpp"

namespace {

void register_types(tendril::Registry& r) {
  r.add_integrator("static",
                   "equilibrium path in pseudo-time t (load factor) by Newton: load, displacement "
                   "or arc-length control, line search, adaptive increments",
                   tendril::statics::static_schema(), [](const tendril::IntegratorArgs& a) {
                     tendril::statics::StaticSettings s = tendril::statics::read_settings(a.params);
                     // The control node is decided by the scene: at check, with its key.
                     const tendril::Model* model = tendril::model_for_factory();
                     if (model && s.control.given()) (void)tendril::statics::resolve_control(s.control, *model);
                     return std::make_unique<tendril::statics::StaticIntegrator>(std::move(s));
                   });
}

}  // namespace

TENDRIL_PLUGIN("static", register_types)
