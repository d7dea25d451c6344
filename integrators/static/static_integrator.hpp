#pragma once
// The "static" integrator: equilibrium paths in pseudo-time t (the load factor) by Newton,
// with load, displacement or arc-length control, adaptive increments and step cut-back.
#include <tendril/run.hpp>

#include "settings.hpp"

namespace tendril::statics {

class StaticIntegrator final : public Integrator {
 public:
  explicit StaticIntegrator(StaticSettings settings) : s_(std::move(settings)) {}
  void run(Run& run) override;

 private:
  StaticSettings s_;
};

}  // namespace tendril::statics
