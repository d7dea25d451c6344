#pragma once
// A shell model built from scene text through the kernel, with a plain Newton loop on the
// kernel's System (assembly + CHOLMOD), for tests that do not need the static integrator.
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <tendril/output.hpp>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril/system.hpp>

namespace shell_test {

struct ShellModel {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  tendril::Model model;
  tendril::Timers timers;
  std::unique_ptr<tendril::System> system;

  explicit ShellModel(const std::string& yaml)
      : model(tendril::build_model_text(yaml, "test", loader)) {
    system = std::make_unique<tendril::System>(model, timers);
  }

  // Newton at time t until |dq|_inf <= tol * scale; returns the iterations used.
  int newton(double t, double tol, double scale, int max_iterations = 30) {
    system->set_time(t);
    std::vector<double> dq;
    for (int it = 1; it <= max_iterations; ++it) {
      system->evaluate(true);
      const auto r = system->residual();
      const auto fr = system->factorize(system->tangent());
      if (!fr.ok) throw std::runtime_error("factorization failed: " + fr.message);
      system->solve(r, dq);
      system->apply_increment(dq);
      double m = 0;
      for (double v : dq) m = std::max(m, std::abs(v));
      if (m <= tol * scale) return it;
    }
    throw std::runtime_error("Newton did not converge");
  }

  // The geometrically linear solution at time t: one Newton iteration from the reference
  // state, K(X) u = f. Published linear benchmarks (Scordelis-Lo, pinched cylinder) compare
  // with this; a full Newton solve adds the geometric nonlinearity.
  void linear_solve(double t) {
    system->set_time(t);
    system->evaluate(true);
    const auto r = system->residual();
    const auto fr = system->factorize(system->tangent());
    if (!fr.ok) throw std::runtime_error("factorization failed: " + fr.message);
    std::vector<double> dq;
    system->solve(r, dq);
    system->apply_increment(dq);
  }

  tendril::StateView view() const { return model.view(); }
  const tendril::Element& body(int b = 0) const { return *model.bodies()[b].element; }
  // Limit-surface positions at the control vertices (the element's output points).
  std::vector<std::array<double, 3>> limit_points(int b = 0) const { return body(b).output(view()).points; }
  double energy_part(const std::string& name) const {
    for (const auto& [n, v] : system->energy_parts())
      if (n == name) return v;
    throw std::runtime_error("no energy part " + name);
  }
};

inline double norm(const std::array<double, 3>& p) { return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); }

// Boundary conditions that hold the rigid motions of an icosphere of radius R centred at the
// origin without touching its symmetric deformations: the poles keep x and y, the xz mirror
// plane keeps y, and the node on the 2-fold axis at azimuth 18 degrees on the equator keeps z.
inline std::string sphere_supports(double R) {
  const auto f = [](double v) { return tendril::format_double(v); };
  return "    boundary:\n"
         "      - {near: [0, 0, " + f(R) + "], fix: [ux, uy]}\n"
         "      - {near: [0, 0, " + f(-R) + "], fix: [ux, uy]}\n"
         "      - {plane: {axis: y, at: 0, tol: " + f(1e-9 * R) + "}, fix: [uy]}\n"
         "      - {near: [" + f(0.9510565163 * R) + ", " + f(0.3090169944 * R) + ", 0], fix: [uz]}\n";
}

}  // namespace shell_test
