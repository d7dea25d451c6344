// Timing and Newton convergence of the reissner_beam element on the paper's ring filament:
// 4000 elements of 1 mm (L = 4 m, R = L / 2 pi), r = 0.5 mm, E = 1 GPa, nu = 1/3.
//
//   build/bin/bench_reissner_beam_ring --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Before the timings it prints Newton studies (node 0 clamped): the reference length changed in
// one step (l = 0.99: tension, SPD tangent, Cholesky; l = 1.01: compression, indefinite
// tangent, LDL^T), and a load-stepped large out-of-plane deflection with the residual and
// correction history of every iteration.
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <tendril/model.hpp>
#include <tendril/params.hpp>
#include <tendril/system.hpp>

#include "corotational.hpp"
#include "reissner_beam_element.hpp"

namespace {

using namespace tendril;
using namespace tendril::beam;

constexpr int kElements = 4000;
constexpr double kPi = std::numbers::pi;

bool g_parallel = false;  // BM_Assembly's second argument

BeamProperties filament(double l) {
  BeamProperties p;
  if (g_parallel) p.parallel_threshold = 512;
  const double E = 1e9, nu = 1.0 / 3, G = E / (2 * (1 + nu)), r = 5e-4;
  const double A = kPi * r * r, I = kPi * std::pow(r, 4) / 4;
  p.stiffness = {E * A, G * 2 * I, E * I, E * I, 6 * (1 + nu) / (7 + 6 * nu) * G * A};
  p.contact_radius = r;
  p.growth = make_constant(l);
  return p;
}

struct Ring {
  Model model;
  Timers timers;
  std::unique_ptr<System> system;

  explicit Ring(double l, Factorization kind) {
    Mesh m;
    const double R = kElements * 1e-3 / (2 * kPi);
    for (int i = 0; i < kElements; ++i) {
      const double phi = 2 * kPi * i / kElements;
      m.nodes.push_back({R * std::cos(phi), R * std::sin(phi), 0.0});
      m.cells.insert(m.cells.end(), {i, (i + 1) % kElements});
    }
    m.closed = true;
    static const Params none;
    auto element = std::make_unique<ReissnerBeamElement>(ElementArgs{none, m, 0, "ring"}, filament(l));
    model.add_body("ring", "reissner_beam", m, std::move(element));
    for (int k = 0; k < 6; ++k) model.add_constraint({k, nullptr});
    model.finalize();
    system = std::make_unique<System>(model, timers);
    system->solver().set_kind(kind);
    system->set_time(0.0);
  }

  double residual_norm() {
    double n = 0;
    for (double v : system->residual()) n = std::max(n, std::fabs(v));
    return n;
  }

  // One Newton iteration: assembly with tangent, factorization, solve, update.
  void iterate() {
    system->evaluate(true);
    const std::vector<double> r = system->residual();
    const FactorResult f = system->factorize(system->tangent());
    if (!f.ok) throw std::runtime_error("factorization failed: " + f.message);
    std::vector<double> dq(r.size());
    system->solve(r, dq);
    system->apply_increment(dq);
  }
};

// Newton from the initial circle after a one-step change of the reference length l.
void growth_study(double l, Factorization kind, const char* label) {
  Ring ring(l, kind);
  std::printf("Newton study, %s (l = %.2f in one step, %s), %d elements, %d equations\n", label, l,
              kind == Factorization::Cholesky ? "Cholesky" : "LDL^T", kElements, ring.system->num_equations());
  for (int it = 0; it < 10; ++it) {
    ring.system->evaluate(false);
    const double r = ring.residual_norm();
    std::printf("  iteration %d  |r|_inf = %.3e N\n", it, r);
    if (r < 1e-9) break;
    ring.iterate();
  }
}

// Load-stepped Newton on a large out-of-plane deflection: node 0 clamped, a dead force F t
// along z at the opposite node, t = 0.2, 0.4, ..., 1. Prints |r| and the largest position
// correction |dx| per iteration; |r| stops at the round-off floor eps |x| EA / Le ~ 1e-10 N,
// the corrections show the quadratic convergence below it.
void out_of_plane_study(double F) {
  Ring ring(1.0, Factorization::LDLT);
  const int dof = 6 * (kElements / 2) + 2;
  ring.model.add_load({dof, F, make_linear(0.0, 1.0)});
  ring.system = std::make_unique<System>(ring.model, ring.timers);
  ring.system->solver().set_kind(Factorization::LDLT);
  std::printf("Newton study, out-of-plane force %.1e N at the node opposite the clamp, 5 load steps (LDL^T)\n", F);
  int total = 0;
  for (int step = 1; step <= 5; ++step) {
    ring.system->set_time(0.2 * step);
    std::printf("  step %d (t = %.1f):", step, 0.2 * step);
    int it = 0;
    for (; it < 20; ++it) {
      ring.system->evaluate(true);
      const std::vector<double> r = ring.system->residual();
      double rn = 0;
      for (double v : r) rn = std::max(rn, std::fabs(v));
      const FactorResult f = ring.system->factorize(ring.system->tangent());
      if (!f.ok) throw std::runtime_error("factorization failed: " + f.message);
      std::vector<double> dq(r.size());
      ring.system->solve(r, dq);
      double dx = 0;
      for (std::size_t e = 0; e < dq.size(); ++e)
        if (ring.model.equation_dof(int(e)) % 6 < 3) dx = std::max(dx, std::fabs(dq[e]));
      std::printf("  |r| %.1e |dx| %.1e;", rn, dx);
      if (dx < 1e-13) break;
      ring.system->apply_increment(dq);
    }
    total += it;
    const double z = ring.model.state().x[3 * (kElements / 2) + 2];
    std::printf("  -> %d iterations, deflection %.4f m\n", it, z);
  }
  std::printf("  %d Newton iterations in 5 steps\n", total);
}

void BM_ElementKernel(benchmark::State& state) {
  // One element of the bent ring with a small deformation: gradient and tangent.
  const double R = kElements * 1e-3 / (2 * kPi), a = 2 * kPi / kElements;
  const SectionStiffness s = filament(1).stiffness;
  const Vec3 x1(R, 0, 0), x2(R * std::cos(a), R * std::sin(a), 1e-6);
  const Mat3 Q1 = rotation_exp(Vec3(0, 0, 0.5 * kPi)), Q2 = rotation_exp(Vec3(0, 0, 0.5 * kPi + a));
  const Mat3 E0 = reference_element_frame(x1, x2, Q1, Q2);
  const Mat3 C1 = Q1.transpose() * E0, C2 = Q2.transpose() * E0;
  const Mat3 R2 = rotation_exp(Vec3(1e-3, -2e-3, 1e-3)) * Q2;
  const LocalBeam local(s, 1.001e-3);
  CorotationalResult r;
  for (auto _ : state) {
    evaluate_corotational(x1, x2, Q1, R2, C1, C2, local, 1.001e-3, true, true, r);
    benchmark::DoNotOptimize(r.tangent.data());
  }
}
BENCHMARK(BM_ElementKernel);

void BM_Assembly(benchmark::State& state) {
  g_parallel = state.range(1) != 0;
  Ring ring(0.995, Factorization::Cholesky);
  g_parallel = false;
  ring.iterate();  // a deformed state
  const bool tangent = state.range(0) != 0;
  const double before = ring.timers.get("assembly");
  for (auto _ : state) ring.system->evaluate(tangent);
  // Wall time of the kernel's assembly phase per element and evaluation.
  state.counters["assembly_ns_per_element"] =
      (ring.timers.get("assembly") - before) * 1e9 / (double(state.iterations()) * kElements);
}
BENCHMARK(BM_Assembly)->ArgNames({"tangent", "openmp"})->Args({0, 0})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond);

void BM_NewtonIteration(benchmark::State& state) {
  // Assembly + factorization + solve + update; the state is reset every 3 iterations so every
  // measured iteration starts off equilibrium.
  const auto kind = state.range(0) == 0 ? Factorization::Cholesky : Factorization::LDLT;
  Ring ring(kind == Factorization::Cholesky ? 0.995 : 1.005, kind);
  const State start = ring.system->save();
  int count = 0;
  for (auto _ : state) {
    if (count++ % 3 == 0) {
      state.PauseTiming();
      ring.system->restore(start);
      state.ResumeTiming();
    }
    ring.iterate();
  }
  state.SetLabel(kind == Factorization::Cholesky ? "Cholesky (LL^T, CHOLMOD chooses simplicial here)" : "LDL^T (simplicial)");
  const double n = double(state.iterations());
  for (const char* phase : {"assembly", "factorization", "solve"})
    state.counters[std::string(phase) + "_ms"] = ring.timers.get(phase) * 1e3 / n;
}
BENCHMARK(BM_NewtonIteration)->ArgName("ldlt")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  growth_study(0.99, Factorization::Cholesky, "shrinking ring");
  growth_study(1.01, Factorization::LDLT, "growing ring");
  out_of_plane_study(5e-6);
  std::printf("solver: %s\n\n", LinearSolver::backend_description().c_str());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
