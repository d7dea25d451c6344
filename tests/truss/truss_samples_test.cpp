// The truss plugin's registered conformance samples, assembled by the kernel: the assembled
// internal force is the derivative of the assembled energy and the tangent the derivative of
// the force (central differences), at a randomly perturbed, stretched state and a time where
// the growth law has changed the reference lengths.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <tendril/plugin_loader.hpp>
#include <tendril/registry.hpp>
#include <tendril/scene.hpp>
#include <tendril/system.hpp>

namespace {

TEST(TrussSamples, AssembledForceAndTangentAreDerivatives) {
  tendril::Registry registry;
  tendril::PluginLoader loader(registry);
  loader.require(tendril::Kind::Element, "truss", {});
  const tendril::TypeInfo* info = registry.find(tendril::Kind::Element, "truss");
  ASSERT_NE(info, nullptr);
  ASSERT_GE(info->samples.size(), 2u);
  std::mt19937 rng(7);
  for (const auto& sample : info->samples) {
    SCOPED_TRACE(sample.name);
    tendril::Model model = tendril::build_model_text(sample.scene_yaml, sample.name, loader);
    tendril::Timers timers;
    tendril::System sys(model, timers);
    sys.set_time(0.7);
    const int n = sys.num_equations();
    ASSERT_EQ(n, 3 * model.num_nodes());  // no constraints in a sample
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    std::vector<double> dq(n);
    for (double& v : dq) v = u(rng);
    sys.apply_increment(dq);

    sys.evaluate(true);
    const std::vector<double> g = sys.internal_force();
    const tendril::SparseMatrix K = sys.tangent();
    double g_scale = 0, k_scale = 0;
    for (double v : g) g_scale = std::max(g_scale, std::abs(v));
    for (double v : K.value) k_scale = std::max(k_scale, std::abs(v));
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
      std::vector<double> e(n, 0.0);
      e[i] = h;
      sys.apply_increment(e, 1.0);
      sys.evaluate(false);
      const double Ep = sys.energy();
      const std::vector<double> gp = sys.internal_force();
      sys.apply_increment(e, -2.0);
      sys.evaluate(false);
      const double Em = sys.energy();
      const std::vector<double> gm = sys.internal_force();
      sys.apply_increment(e, 1.0);
      EXPECT_NEAR((Ep - Em) / (2 * h), g[i], 1e-6 * g_scale) << "force " << i;
      std::vector<double> Kcol(n, 0.0), ei(n, 0.0);
      ei[i] = 1.0;
      K.multiply(ei.data(), Kcol.data());
      for (int j = 0; j < n; ++j)
        EXPECT_NEAR((gp[j] - gm[j]) / (2 * h), Kcol[j], 1e-6 * k_scale) << "tangent " << j << "," << i;
    }
  }
}

}  // namespace
