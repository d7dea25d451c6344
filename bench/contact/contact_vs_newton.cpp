// The cost of contact against one Newton iteration of the same model, at the paper's size: a
// 4096-element ring filament (r = 0.5 mm) wound on a sphere just inside a level-5 sheet
// (20480 triangles, R = 10 mm, h = 0.5 mm; sigma = 20, gamma = 400, epsilon = 1e4), pressing on
// it and crossing itself. Times per repetition (median of --reps):
//   search   begin_step: the candidate search (BVH refit or build, pair query)
//   narrow   the hertz_coulomb contribution's evaluate with tangent (narrow phase, Hertz, blocks)
//   assembly System::evaluate(true) of the whole model (includes narrow)
//   factor   System::factorize of the effective tangent newmark factorizes, K + M / (beta dt^2)
//            (beta = 1/4, --dt, default 1e-5 s: the step the ring-in-sheet template takes;
//            --dt 0: the static tangent K), with the solver the model picks
//   solve    System::solve
// Times are process CPU time. ratio = (search + narrow) / (assembly + factor + solve). Writes a CSV (--out).
//   bench_contact_vs_newton [--reps 5] [--level 5] [--elements 4096] [--dt 1e-5] [--out contact_vs_newton.csv]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tendril/format.hpp"
#include "tendril/output.hpp"
#include "tendril/plugin_loader.hpp"
#include "tendril/scene.hpp"
#include "tendril/sink.hpp"
#include "tendril/system.hpp"
#include "tendril/timers.hpp"

#include "inertia.hpp"

namespace {

// Process CPU time (all threads, BLAS included): the machine is shared, wall time is not ours.
double now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A closed curve of n windings about z on the sphere of radius a, its latitude swinging by
// +-0.6 rad m times per turn of the parameter: a band of coils that cross each other.
std::string wound_ring(int elements, double a, int windings) {
  std::ostringstream s;
  s << "[";
  for (int i = 0; i < elements; ++i) {
    const double u = 2 * M_PI * i / elements;
    const double lat = 0.6 * std::sin(7 * u), lon = windings * u;
    if (i) s << ", ";
    s << "[" << tendril::format_double(a * std::cos(lat) * std::cos(lon)) << ", "
      << tendril::format_double(a * std::cos(lat) * std::sin(lon)) << ", " << tendril::format_double(a * std::sin(lat))
      << "]";
  }
  s << "]";
  return s.str();
}

std::string cells(int elements) {
  std::ostringstream s;
  s << "[";
  for (int i = 0; i < elements; ++i) s << (i ? ", " : "") << "[" << i << ", " << (i + 1) % elements << "]";
  s << "]";
  return s.str();
}

struct NullSink : tendril::LocalSink {
  explicit NullSink(bool tangent) { request_.tangent = tangent; }
  double sum = 0;
  void add(int, const double* f, const double*) override {
    if (f) sum += f[0];
  }
  void add_energy(int, double v) override { sum += v; }
};

}  // namespace

int main(int argc, char** argv) {
  int reps = 5, level = 5, elements = 4096;
  double dt = 1e-5;
  std::string out = "contact_vs_newton.csv";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--level")) level = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--elements")) elements = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--dt")) dt = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--out")) out = argv[i + 1];
  }
  const double R = 0.010, r = 0.0005, h = 0.0005;
  const double R_mesh = R / (1 - 0.0231 * std::pow(4.0, 2 - level));
  // Centre line 0.9 r inside the sheet's inner surface: every coil presses on the sheet by 0.1 r.
  const double a = R - h / 2 - 0.9 * r;
  const std::string scene = R"(
bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333333333, rho: 1000}
    section: {r: 0.0005}
    mesh: {generator: explicit, nodes: )" + wound_ring(elements, a, 9) + R"(, cells: )" + cells(elements) + R"(}
    boundary:
      - {nodes: [0], fix: all}
  - name: sheet
    element: loop_shell
    mesh: {generator: icosphere, radius: )" + tendril::format_double(R_mesh) + R"(, level: )" + std::to_string(level) + R"(}
    material: {E: 1.0e5, nu: 0.3333333333333333, density: 1000}
    thickness: 0.0005
    boundary:
      - {near: [0, 0, )" + tendril::format_double(R_mesh) + R"(], fix: all}
      - {near: [0, 0, )" + tendril::format_double(-R_mesh) + R"(], fix: all}
      - {near: [)" + tendril::format_double(R_mesh) + R"(, 0, 0], fix: [uy]}
interactions:
  - type: hertz_coulomb
    bodies: [filament, sheet]
    material: {E: [1.0e9, 1.0e5], nu: [0.3333333333333333]}
integrator: {type: static, method: load, steps: 1}
)";
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  tendril::SceneOptions opt;
  opt.output_dir = "contact_vs_newton_out";
  auto s = tendril::load_scene_text(scene, "packed ring in sheet", opt, loader);
  tendril::Timers timers;
  tendril::System sys(s->model, timers);
  auto* contact = s->model.interactions()[0].model.get();
  std::vector<double> t_search, t_narrow, t_asm, t_fact, t_solve;
  std::vector<double> x(size_t(sys.num_equations()));
  tendril::dynamics::Inertia inertia;
  int active = 0;
  for (int k = 0; k < reps + 1; ++k) {  // the first repetition builds trees and the pattern: not counted
    double t0 = now();
    sys.begin_step();
    const double search = now() - t0;
    NullSink sink(true);
    t0 = now();
    contact->evaluate(s->model.view(), sink);
    const double narrow = now() - t0;
    t0 = now();
    sys.evaluate(true);
    const double assembly = now() - t0;
    t0 = now();
    tendril::SparseMatrix S = sys.tangent();
    if (dt > 0) {  // newmark's effective tangent (the inertia part of its linearization)
      inertia.assemble(sys);
      inertia.add_translational(S, 4 / (dt * dt));
      inertia.add_rotational(S, s->model, 4 / (dt * dt));
    }
    auto fr = sys.factorize(S);
    if (!fr.ok && sys.solver().kind() == tendril::Factorization::Cholesky) {
      // As the integrators do when the tangent is not positive definite.
      std::printf("tangent not positive definite: LDL^T\n");
      sys.solver().set_kind(tendril::Factorization::LDLT);
      t0 = now();
      fr = sys.factorize(S);
    }
    const double factor = now() - t0;
    const auto b = sys.residual();
    t0 = now();
    if (fr.ok) sys.solve(b, x);
    const double solve = now() - t0;
    sys.reject_step();
    if (!fr.ok) std::fprintf(stderr, "factorization failed: %s\n", fr.message.c_str());
    active = int(contact->quantities(s->model.view()).size());
    for (const auto& [name, v] : contact->quantities(s->model.view()))
      if (name.rfind("contacts_", 0) == 0 && k == 0) std::printf("%s %g\n", name.c_str(), v);
    if (k == 0) continue;
    t_search.push_back(search);
    t_narrow.push_back(narrow);
    t_asm.push_back(assembly);
    t_fact.push_back(factor);
    t_solve.push_back(solve);
  }
  (void)active;
  std::ostringstream csv;
  csv << "rep,search_s,narrow_s,assembly_s,factorization_s,solve_s,ratio\n";
  std::vector<double> ratios;
  for (int k = 0; k < reps; ++k) {
    const double ratio = (t_search[k] + t_narrow[k]) / (t_asm[k] + t_fact[k] + t_solve[k]);
    ratios.push_back(ratio);
    csv << k << "," << t_search[k] << "," << t_narrow[k] << "," << t_asm[k] << "," << t_fact[k] << "," << t_solve[k]
        << "," << ratio << "\n";
  }
  tendril::write_file_atomic(out, csv.str());
  std::printf("equations %d, dt %g (0: static tangent), factorization %s, solver %s\n", sys.num_equations(), dt,
              sys.solver().kind() == tendril::Factorization::Cholesky ? "Cholesky" : "LDL^T",
              tendril::LinearSolver::backend_description().c_str());
  std::printf("median: search %.4g s, narrow %.4g s, assembly %.4g s, factorization %.4g s, solve %.4g s\n",
              median(t_search), median(t_narrow), median(t_asm), median(t_fact), median(t_solve));
  std::printf("median ratio (search + narrow) / (assembly + factorization + solve) = %.4g\n", median(ratios));
  return 0;
}
