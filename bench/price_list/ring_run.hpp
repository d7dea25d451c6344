#pragma once
// One growth run of the default scene's ring in the rigid sphere (tests/newmark/growth_contact.hpp)
// to its first self-contact, measuring what the price list compares:
//   l*        the l at which far-apart centreline segments come within 2r, linear in l between
//             the accepted steps around it (as the growth test takes it);
//   U_b(l_b)  the bending energy at a fixed l before contact, quadratic in l through the two
//             accepted steps around l_b and the next one;
//   shape     the node positions at l*, linear between the same two steps as l*.
// The wall time is the integrator's alone: the probe's own time (contact test, copies) is
// measured and taken off.
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril_test/recording_run.hpp>

#include "far_contact.hpp"
#include "growth_contact.hpp"

namespace tendril::price_list {

struct RunResult {
  double l_star = 0;        // 0: no contact before t_end
  double bending = 0;       // U_b at l_b (J); 0: l_b not reached
  std::vector<double> x;    // node positions at l*, 3 per node
  RunStats stats;
  double wall = 0;          // s, without the probe
  double probe = 0;         // s spent in the probe
};

// Quadratic Lagrange interpolation of y(l) at l0 through the two samples around it and the next.
inline double quadratic_at(const std::vector<double>& l, const std::vector<double>& y, double l0) {
  std::size_t k = 1;
  while (k + 1 < l.size() && l[k] < l0) ++k;  // l[k-1] < l0 <= l[k] (l ascending)
  std::size_t a = k - 1;                      // l[k-1], l[k], l[k+1]
  if (a + 2 >= l.size()) a = l.size() - 3;
  double v = 0;
  for (std::size_t i = a; i < a + 3; ++i) {
    double w = 1;
    for (std::size_t j = a; j < a + 3; ++j)
      if (j != i) w *= (l0 - l[j]) / (l[i] - l[j]);
    v += w * y[i];
  }
  return v;
}

inline RunResult run_to_contact(const std::string& integrator, int elements, double l_b, const std::string& body_extra = "") {
  using clock = std::chrono::steady_clock;
  Registry registry;
  PluginLoader loader(registry);
  std::string text = growth::ring_scene(integrator, elements);
  if (!body_extra.empty()) {  // extra keys of the filament's body block (e.g. mass_matrix)
    const std::string anchor = "    reference: straight\n";
    text.insert(text.find(anchor) + anchor.size(), "    " + body_extra + "\n");
  }
  auto scene = load_scene_text(text, "price_list.yaml", SceneOptions{}, loader);
  const double contact = 2 * growth::kRadius, cutoff = 8 * growth::kRadius;
  RunResult r;
  std::vector<double> ls, ub, last_x;
  double last_l = 1, last_d = std::numeric_limits<double>::infinity();
  double probe = 0;
  std::unique_ptr<testing::RecordingRun> run;
  run = std::make_unique<testing::RecordingRun>(scene->model, [&](const Model& m, const StepInfo&) {
    const auto start = clock::now();
    const std::vector<double>& x = m.state().x;
    const double l = std::exp(growth::kRate * m.state().t);
    double d = far_segment_distance_below(x, elements, cutoff);
    if (d < contact && r.l_star == 0) {
      if (!std::isfinite(last_d)) last_d = testing::far_segment_distance(last_x, elements);  // one big step
      const double w = (last_d - contact) / (last_d - d);
      r.l_star = last_l + w * (l - last_l);
      r.x.resize(3 * elements);
      for (int i = 0; i < 3 * elements; ++i) r.x[i] = (1 - w) * last_x[i] + w * x[i];
      run->stop_after = 0;
    } else if (r.l_star == 0) {
      double bending = 0;
      for (const auto& [name, value] : run->system().energy_parts())
        if (name == "filament.bending") bending = value;
      ls.push_back(l), ub.push_back(bending);
      last_x.assign(x.begin(), x.begin() + 3 * elements);
      last_l = l, last_d = d;
    }
    probe += std::chrono::duration<double>(clock::now() - start).count();
  });
  const auto start = clock::now();
  scene->integrator->run(*run);
  r.probe = probe;
  r.wall = std::chrono::duration<double>(clock::now() - start).count() - probe;
  r.stats = run->stats();
  if (ls.size() >= 3 && ls.back() >= l_b) r.bending = quadratic_at(ls, ub, l_b);
  return r;
}

}  // namespace tendril::price_list
