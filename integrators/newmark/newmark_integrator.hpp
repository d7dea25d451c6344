#pragma once
// The "newmark" integrator: implicit Newmark (default constant average acceleration,
// beta = 1/4, gamma = 1/2) with Newton correction, Rayleigh damping, adaptive time steps
// with rejection, stop conditions and checkpoint/resume.
#include <tendril/run.hpp>

#include "newmark_settings.hpp"

namespace tendril::newmark {

class NewmarkIntegrator final : public Integrator {
 public:
  explicit NewmarkIntegrator(NewmarkSettings s) : s_(std::move(s)) {}
  void run(Run& run) override;

 private:
  NewmarkSettings s_;
};

}  // namespace tendril::newmark
