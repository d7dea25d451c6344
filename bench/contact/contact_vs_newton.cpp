// The cost of contact against one Newton iteration of the same model, at the paper's size: a
// ring filament (r = 0.5 mm, E_f = 1 GPa) packed as one closed double spiral over the whole
// inside of a Loop sheet (R = 10 mm, h = 0.5 mm, E_s = 1e5 Pa; sigma = 20, gamma = 400,
// epsilon = 1e4; level 5: 20480 triangles), each coil overlapping its neighbours and the sheet
// by --overlap r (spiral_packing.hpp). Times per repetition (median of --reps):
//   search   System::begin_step: the candidate search (BVH refit, pair query) and the
//            candidates' lagged data
//   narrow   the hertz_coulomb contribution's evaluate with tangent (narrow phase, Hertz, blocks)
//   assembly System::evaluate(true) of the whole model (includes narrow)
//   factor   System::factorize of the effective tangent newmark factorizes, K + M / (beta dt^2)
//            (beta = 1/4, --dt, default 1e-5 s: the step the ring-in-sheet template takes;
//            --dt 0: the static tangent K), with the solver the model picks
//   solve    System::solve
// Times are process CPU time. ratio = (search + narrow) / (assembly + factor + solve). Writes a CSV (--out).
//   bench_contact_vs_newton [--reps 5] [--level 5] [--elements 4000] [--overlap 0.01] [--dt 1e-5]
//                           [--pairs "filament-sheet, ..."] [--diagnose 1] [--ldlt 0] [--out contact_vs_newton.csv]
//   --diagnose 1: the lowest eigenvalue of every contact pair's block against the nodes' inertia;
//   --ldlt 0: no LDL^T when Cholesky fails (that factorization is then not timed);
//   --clock wall: wall time instead of process CPU time; --hash 1: hashes of the residual,
//   tangent and first correction (two builds bit for bit). Every repetition also times each
//   body's evaluate into a sink that drops its blocks (the element loops without the scatter).
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "tendril/contact_geometry.hpp"
#include "tendril/format.hpp"
#include "tendril/output.hpp"
#include "tendril/plugin_loader.hpp"
#include "tendril/scene.hpp"
#include "tendril/sink.hpp"
#include "tendril/system.hpp"
#include "tendril/timers.hpp"

#include "inertia.hpp"
#include "refit_query.hpp"
#include "spiral_packing.hpp"

namespace {

constexpr double R = 0.010, r = 0.0005, h = 0.0005;

// Process CPU time (all threads, BLAS included): the machine is shared, wall time is not ours.
// `--clock wall` times in wall time instead (what threads shorten).
bool wall_clock = false;
double now() {
  timespec ts;
  clock_gettime(wall_clock ? CLOCK_MONOTONIC : CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// FNV-1a over the bytes of a vector: `--hash 1` prints it for the residual, the tangent and the
// first correction, so two builds can be checked bit for bit.
std::uint64_t hash_bytes(const std::vector<double>& v) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  for (std::size_t i = 0; i < v.size() * sizeof(double); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double peak_rss_gb() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / (1024.0 * 1024.0);
}

std::string sheet_body(double R_mesh, int level) {
  const std::string Rm = tendril::format_double(R_mesh);
  return R"(
  - name: sheet
    element: loop_shell
    mesh: {generator: icosphere, radius: )" + Rm + R"(, level: )" + std::to_string(level) + R"(}
    material: {E: 1.0e5, nu: 0.3333333333333333, density: 1000}
    thickness: 0.0005
    boundary:
      - {near: [0, 0, )" + Rm + R"(], fix: all}
      - {near: [0, 0, -)" + Rm + R"(], fix: all}
      - {near: [)" + Rm + R"(, 0, 0], fix: [uy]}
)";
}

std::string node_list(const std::vector<bench::Vec>& p) {
  std::ostringstream s;
  s << "[";
  for (std::size_t i = 0; i < p.size(); ++i)
    s << (i ? ", " : "") << "[" << tendril::format_double(p[i][0]) << ", " << tendril::format_double(p[i][1]) << ", "
      << tendril::format_double(p[i][2]) << "]";
  s << "]";
  return s.str();
}

std::string ring_cells(int elements) {
  std::ostringstream s;
  s << "[";
  for (int i = 0; i < elements; ++i) s << (i ? ", " : "") << "[" << i << ", " << (i + 1) % elements << "]";
  s << "]";
  return s.str();
}

// The sheet's contact surface (triangles on the limit points of its control nodes) in the
// reference configuration, from a model of the sheet alone.
void sheet_surface(const std::string& sheet_yaml, tendril::PluginLoader& loader, std::vector<bench::Vec>& vertices,
                   std::vector<std::array<int, 3>>& triangles) {
  tendril::Model m = tendril::build_model_text("bodies:" + sheet_yaml, "sheet alone", loader);
  const auto& b = m.bodies()[0];
  tendril::ContactGeometry g({tendril::BodyRef{b.name, b.first_node, b.num_nodes, b.element.get()}});
  g.refresh(m.view());
  for (int v = 0; v < g.num_vertices(); ++v) {
    const double* x = g.vertex_position(v);
    vertices.push_back({x[0], x[1], x[2]});
  }
  for (const auto& t : g.triangles()) triangles.push_back({t.v0, t.v1, t.v2});
}

// Which body, node and DOF an equation belongs to, for a failed factorization.
std::string describe_equation(const tendril::Model& m, int eq) {
  if (eq < 0 || eq >= m.num_equations()) return "equation " + std::to_string(eq) + " (unknown)";
  const int dof = m.equation_dof(eq), node = m.dof_node(dof);
  std::string body = "?";
  int local = node;
  for (const auto& b : m.bodies())
    if (node >= b.first_node && node < b.first_node + b.num_nodes) body = b.name, local = node - b.first_node;
  return "equation " + std::to_string(eq) + ": body " + body + ", node " + std::to_string(local) + ", dof " +
         std::to_string(dof - m.node_first_dof(node));
}

double diagonal(const tendril::SparseMatrix& S, int j) {
  for (int p = S.col_ptr[j]; p < S.col_ptr[j + 1]; ++p)
    if (S.row[p] == j) return S.value[p];
  return 0.0;
}

struct NullSink : tendril::LocalSink {
  explicit NullSink(bool tangent) { request_.tangent = tangent; }
  double sum = 0;
  void add(int, const double* f, const double*) override {
    if (f) sum += f[0];
  }
  void add_energy(int, double v) override { sum += v; }
};

// Takes the blocks and drops them (the bodies add from several threads): the element loops
// cost without the scatter into the matrix.
struct QuietSink : tendril::LocalSink {
  explicit QuietSink(bool tangent) { request_.tangent = tangent; }
  void add(int, const double*, const double*) override {}
  void add_energy(int, double) override {}
};

// The contact's tangent pair by pair: the lowest eigenvalue of each pair's block (its
// translations; rotations carry no contact stiffness without friction), to find which pairs
// make the tangent indefinite.
struct PairSpectrumSink : tendril::LocalSink {
  const tendril::CouplingList& groups;
  const tendril::StateView& state;
  std::vector<double> lowest;  // per group
  PairSpectrumSink(const tendril::CouplingList& g, const tendril::StateView& s) : groups(g), state(s) {
    request_.tangent = true;
    lowest.assign(std::size_t(g.size()), 0.0);
  }
  void add(int g, const double*, const double* K) override {
    if (!K) return;
    int m = 0;
    std::vector<int> translations;
    for (int k = 0; k < groups.group_size(g); ++k) {
      const int dofs = state.dofs(groups.group(g)[k]);
      for (int i = 0; i < 3; ++i) translations.push_back(m + i);
      m += dofs;
    }
    const int n = int(translations.size());
    Eigen::MatrixXd A(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = K[std::size_t(translations[i]) * m + translations[j]];
    lowest[g] = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues()(0);
  }
  void add_energy(int, double) override {}
};

}  // namespace

int main(int argc, char** argv) {
  int reps = 5, level = 5, elements = 4000;
  bool diagnose = false, fallback = true, hash = false;
  double dt = 1e-5, overlap = 0.01;
  std::string out = "contact_vs_newton.csv", pairs = "filament-filament, filament-sheet, sheet-sheet";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--level")) level = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--elements")) elements = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--overlap")) overlap = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--dt")) dt = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--out")) out = argv[i + 1];
    else if (!std::strcmp(argv[i], "--pairs")) pairs = argv[i + 1];
    else if (!std::strcmp(argv[i], "--diagnose")) diagnose = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--ldlt")) fallback = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--hash")) hash = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--clock")) wall_clock = !std::strcmp(argv[i + 1], "wall");
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  const double t_start = now();
  // Meshed so that the Loop limit surface has about radius R.
  const double R_mesh = R / (1 - 0.0231 * std::pow(4.0, 2 - level));
  const std::string sheet_yaml = sheet_body(R_mesh, level);
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);

  // The packing: coils (2 - overlap) r apart on the sphere of the centre line, each node
  // r + h/2 - overlap r below the sheet's middle surface (its limit-point triangles).
  std::vector<bench::Vec> sheet_vertices;
  std::vector<std::array<int, 3>> sheet_triangles;
  sheet_surface(sheet_yaml, loader, sheet_vertices, sheet_triangles);
  const double clearance = r + h / 2 - overlap * r;
  const double a = R - clearance, spacing = (2 - overlap) * r;
  double length = 0;
  const auto directions = bench::double_spiral(elements, a, spacing, length);
  const auto nodes = bench::place_below_surface(directions, sheet_vertices, sheet_triangles, clearance);
  std::printf("ring: %d elements of %.4g mm, length %.4g m (l = L / (2 pi a) = %.3g), coil spacing %.4g r, "
              "sheet clearance r + h/2 - %.3g r\n",
              elements, 1e3 * length / elements, length, length / (2 * M_PI * a), spacing / r, overlap);

  const std::string scene = R"(
bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333333333, rho: 1000}
    section: {r: 0.0005}
    mesh: {generator: explicit, nodes: )" + node_list(nodes) + R"(, cells: )" + ring_cells(elements) + R"(}
    boundary:
      - {nodes: [0], fix: all})" + sheet_yaml + R"(
interactions:
  - type: hertz_coulomb
    bodies: [filament, sheet]
    pairs: [)" + pairs + R"(]
    material: {E: [1.0e9, 1.0e5], nu: [0.3333333333333333]}
integrator: {type: static, method: load, steps: 1}
)";
  tendril::SceneOptions opt;
  opt.output_dir = "contact_vs_newton_out";
  auto s = tendril::load_scene_text(scene, "packed ring in sheet", opt, loader);
  tendril::Timers timers;
  tendril::System sys(s->model, timers);
  auto* contact = s->model.interactions()[0].model.get();
  std::printf("equations %d, set-up %.3g s CPU, peak memory %.3g GB\n", sys.num_equations(), now() - t_start,
              peak_rss_gb());
  std::vector<double> t_search, t_narrow, t_asm, t_fact, t_solve;
  std::vector<std::vector<double>> t_bodies;
  std::vector<double> x(size_t(sys.num_equations()));
  tendril::dynamics::Inertia inertia;
  double active[3] = {0, 0, 0}, deepest[3] = {0, 0, 0};
  tendril::ContactRecord deepest_record[3];
  bool failed = false;
  bench::RefitQuery bare;
  for (int k = 0; k < reps + 1; ++k) {  // the first repetition builds trees and the pattern: not counted
    double t0 = now();
    sys.begin_step();
    const double search = now() - t0;
    if (k == 0) std::printf("peak memory after the first search (and the pattern): %.3g GB\n", peak_rss_gb());
    NullSink sink(true);
    t0 = now();
    contact->evaluate(s->model.view(), sink);
    const double narrow = now() - t0;
    std::vector<double> body_times;  // each body's evaluate with tangent, into a QuietSink
    for (const auto& body : s->model.bodies()) {
      QuietSink quiet(true);
      t0 = now();
      body.element->evaluate(s->model.view(), quiet);
      body_times.push_back(now() - t0);
    }
    t0 = now();
    sys.evaluate(true);
    const double assembly = now() - t0;
    tendril::SparseMatrix S = sys.tangent();
    if (dt > 0) {  // newmark's effective tangent (the inertia part of its linearization)
      inertia.assemble(sys);
      inertia.add_translational(S, 4 / (dt * dt));
      inertia.add_rotational(S, s->model, 4 / (dt * dt));
    }
    t0 = now();
    auto fr = sys.factorize(S);
    if (!fr.ok && fallback && sys.solver().kind() == tendril::Factorization::Cholesky) {
      // As the integrators do when the tangent is not positive definite.
      std::printf("Cholesky failed (%s; %s, diagonal %.4g): LDL^T\n", fr.message.c_str(),
                  describe_equation(s->model, fr.failed_column).c_str(),
                  fr.failed_column >= 0 ? diagonal(S, fr.failed_column) : 0.0);
      sys.solver().set_kind(tendril::Factorization::LDLT);
      t0 = now();
      fr = sys.factorize(S);
      if (fr.ok) std::printf("LDL^T: %d negative pivots\n", fr.negative_pivots);
    }
    const double factor = now() - t0;
    const auto b = sys.residual();
    t0 = now();
    if (fr.ok) sys.solve(b, x);
    const double solve = now() - t0;
    if (k == 0) {
      std::vector<double> force[3];
      for (const auto& c : contact->contacts(s->model.view()))
        if (c.kind >= 0 && c.kind < 3) {
          active[c.kind] += 1;
          force[c.kind].push_back(c.normal_force);
          if (c.gap < deepest[c.kind]) deepest[c.kind] = c.gap, deepest_record[c.kind] = c;
        }
      for (int t = 0; t < 2; ++t) {
        const auto& c = deepest_record[t];
        const double* p = c.point;
        std::printf("  deepest %s: primitives %d and %d, at polar angle %.3g rad\n", t ? "filament-sheet" : "filament-filament",
                    c.primitive_a, c.primitive_b, std::atan2(std::hypot(p[0], p[1]), p[2]));
      }
      std::printf("active contacts: filament-filament %g (deepest overlap %.3g r), filament-sheet %g (%.3g r), "
                  "sheet-sheet %g\n",
                  active[0], -deepest[0] / r, active[1], -deepest[1] / r, active[2]);
      if (!force[0].empty() && !force[1].empty())
        std::printf("  median normal force: filament-filament %.3g N, filament-sheet %.3g N\n", median(force[0]),
                    median(force[1]));
      if (diagnose) {
        const auto view = s->model.view();
        PairSpectrumSink spectrum(contact->couplings(), view);
        contact->evaluate(view, spectrum);
        const auto& groups = contact->couplings();
        int negative = 0, worst = -1;
        for (int g = 0; g < groups.size(); ++g)
          if (spectrum.lowest[g] < 0) {
            ++negative;
            if (worst < 0 || spectrum.lowest[g] < spectrum.lowest[worst]) worst = g;
          }
        // The lumped translational inertia of a filament node in the effective tangent.
        const double m_node = 1000 * M_PI * r * r * length / elements;
        std::printf("pair blocks with a negative eigenvalue: %d of %d; filament node inertia m 4/dt^2 = %.3g N/m\n",
                    negative, groups.size(), dt > 0 ? m_node * 4 / (dt * dt) : 0.0);
        if (worst >= 0) {
          std::printf("  lowest %.4g N/m, pair of nodes", spectrum.lowest[worst]);
          for (int k = 0; k < groups.group_size(worst); ++k) std::printf(" %d", groups.group(worst)[k]);
          const double* p = view.x + 3 * std::size_t(groups.group(worst)[0]);
          std::printf(" (polar angle %.3g rad)\n", std::atan2(std::hypot(p[0], p[1]), p[2]));
        }
        // Histogram of the negative eigenvalues against the node inertia.
        const double bounds[] = {1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8};
        for (double bnd : bounds) {
          int c = 0;
          for (int g = 0; g < groups.size(); ++g) c += spectrum.lowest[g] < -bnd;
          std::printf("  below -%g N/m: %d\n", bnd, c);
        }
      }
      {
        // The bare search (boxes, refit, queries) on the same primitives, outside the interaction.
        std::vector<tendril::BodyRef> refs;
        for (const auto& b : s->model.bodies()) refs.push_back({b.name, b.first_node, b.num_nodes, b.element.get()});
        tendril::ContactGeometry geometry(refs);
        geometry.refresh(s->model.view());
        bare = bench::time_refit_query(geometry, std::max(reps, 1));
        std::printf("refit + query alone: %.4g s (median of %d); candidates filament-filament %zu, filament-sheet %zu, "
                    "sheet-sheet %zu (the interaction's: %d)\n",
                    bare.seconds, std::max(reps, 1), bare.ff, bare.fs, bare.ss, contact->couplings().size());
      }
      double dx = 0;
      for (double v : x) dx = std::max(dx, std::abs(v));
      std::printf("first Newton correction: max |dx| %.3g (m or rad)\n", dx);
      if (hash)
        std::printf("hash: residual %016llx, tangent %016llx, correction %016llx\n", (unsigned long long)hash_bytes(b),
                    (unsigned long long)hash_bytes(sys.tangent().value), (unsigned long long)hash_bytes(x));
    }
    sys.reject_step();
    if (!fr.ok) {
      std::fprintf(stderr, "factorization failed: %s (%s, diagonal %.4g)\n", fr.message.c_str(),
                   describe_equation(s->model, fr.failed_column).c_str(),
                   fr.failed_column >= 0 ? diagonal(S, fr.failed_column) : 0.0);
      failed = true;
    }
    std::printf("rep %d: search %.4g s, narrow %.4g s, assembly %.4g s, factorization %.4g s, solve %.4g s, "
                "peak memory %.3g GB\n",
                k, search, narrow, assembly, factor, solve, peak_rss_gb());
    std::printf("rep %d: element loops without the scatter:", k);
    for (std::size_t b = 0; b < body_times.size(); ++b)
      std::printf(" %s %.4g s", s->model.bodies()[b].name.c_str(), body_times[b]);
    std::printf("\n");
    std::fflush(stdout);
    if (k == 0) continue;
    t_bodies.push_back(body_times);
    t_search.push_back(search);
    t_narrow.push_back(narrow);
    t_asm.push_back(assembly);
    t_fact.push_back(factor);
    t_solve.push_back(solve);
  }
  if (reps == 0) return failed ? 1 : 0;  // the packing's numbers only
  std::ostringstream csv;
  csv << "level,elements,equations,overlap_r,candidates,contacts_ff,contacts_fs,deepest_ff_r,deepest_fs_r,refit_query_s,rep,"
         "search_s,narrow_s,assembly_s,factorization_s,solve_s,ratio\n";
  std::vector<double> ratios;
  for (int k = 0; k < reps; ++k) {
    const double ratio = (t_search[k] + t_narrow[k]) / (t_asm[k] + t_fact[k] + t_solve[k]);
    ratios.push_back(ratio);
    csv << level << "," << elements << "," << sys.num_equations() << "," << overlap << "," << contact->couplings().size()
        << "," << active[0] << "," << active[1] << "," << -deepest[0] / r << "," << -deepest[1] / r << ","
        << bare.seconds << "," << k << "," << t_search[k] << "," << t_narrow[k] << ","
        << t_asm[k] << "," << t_fact[k] << "," << t_solve[k] << "," << ratio << "\n";
  }
  tendril::write_file_atomic(out, csv.str());
  std::printf("equations %d, dt %g (0: static tangent), factorization %s, solver %s\n", sys.num_equations(), dt,
              sys.solver().kind() == tendril::Factorization::Cholesky ? "Cholesky" : "LDL^T",
              tendril::LinearSolver::backend_description().c_str());
  std::printf("median: search %.4g s, narrow %.4g s, assembly %.4g s, factorization %.4g s, solve %.4g s\n",
              median(t_search), median(t_narrow), median(t_asm), median(t_fact), median(t_solve));
  std::printf("median element loops without the scatter:");
  for (std::size_t b = 0; b < s->model.bodies().size(); ++b) {
    std::vector<double> v;
    for (const auto& t : t_bodies) v.push_back(t[b]);
    std::printf(" %s %.4g s", s->model.bodies()[b].name.c_str(), median(v));
  }
  std::printf("\n");
  std::printf("median ratio (search + narrow) / (assembly + factorization + solve) = %.4g%s\n", median(ratios),
              failed ? " (factorization failed: not valid)" : "");
  std::vector<double> bare_ratios;
  for (int k = 0; k < reps; ++k) bare_ratios.push_back((bare.seconds + t_narrow[k]) / (t_asm[k] + t_fact[k] + t_solve[k]));
  std::printf("with the bare refit + query as the search: ratio %.4g\n", median(bare_ratios));
  std::printf("peak memory %.3g GB; times in %s\n", peak_rss_gb(), wall_clock ? "wall time" : "process CPU time");
  return failed ? 1 : 0;
}
