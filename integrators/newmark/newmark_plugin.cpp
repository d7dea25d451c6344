// Registration of the "newmark" integrator.
#include <memory>

#include <tendril/plugin.hpp>

#include "newmark_integrator.hpp"
#include "newmark_settings.hpp"

namespace {

void register_types(tendril::Registry& r) {
  r.add_integrator("newmark",
                   "implicit Newmark dynamics (default constant average acceleration) with Newton "
                   "correction, SO(3) rotations, Rayleigh damping, adaptive steps, checkpoint/resume",
                   tendril::newmark::newmark_schema(), [](const tendril::IntegratorArgs& a) {
                     return std::make_unique<tendril::newmark::NewmarkIntegrator>(
                         tendril::newmark::read_settings(a.params));
                   });
}

}  // namespace

TENDRIL_PLUGIN("newmark", register_types)
