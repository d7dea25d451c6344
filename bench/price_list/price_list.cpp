// Price list of the ring growing in a rigid sphere (l = e^{2t}, sigma = 20, the default scene's
// ring): for every filament resolution and integrator setting, the wall time to the first
// self-contact and three errors against the reference (the static path at the finest
// resolution with tightened tolerances): l*, U_b at a fixed l before contact, and the shape at
// l*. Wall times are medians over the repetitions, all measured in this one run, so ratios
// between rows are side by side. Output: price_list.csv and price_list_context.txt (README.md).
//
//   bench_price_list [--quick] [--out DIR] [--reps N] [--elements 64,128,...] [--large 4000,...]
//                    [--reference N] [--l-bending 1.8] [--only TEXT] [--commit HASH]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <tendril/linear_solver.hpp>
#include <tendril/output.hpp>

#include "ring_run.hpp"
#include "self_check.hpp"

namespace {

using namespace tendril;

struct Setting {
  std::string method, label, integrator, body_extra;
};

// The static path of tests/newmark/growth_contact.hpp with its Newton tolerance, largest
// arc length and tangent as knobs (its defaults: 1e-8, 0.2, full).
std::string static_path(const std::string& tolerance, const std::string& max_increment, const std::string& tangent) {
  return "type: static, method: arc_length, load_rate: finite_difference, t_end: 0.4, arc_length: {initial: 0.004}, "
         "max_steps: 20000, tolerance: " + tolerance + ", max_increment: " + max_increment + ", tangent: " + tangent;
}

Setting static_setting(const std::string& tolerance, const std::string& max_increment, const std::string& tangent) {
  return {"static", "tolerance " + tolerance + " max_increment " + max_increment + " tangent " + tangent,
          static_path(tolerance, max_increment, tangent), ""};
}

Setting newmark_setting(const std::string& newton, const std::string& tolerance, const std::string& more = "",
                        const std::string& body_extra = "") {
  std::string label = "newton " + newton + " tolerance " + tolerance;
  std::string keys = "newton: " + newton + ", error_tolerance: " + tolerance;
  if (!more.empty()) label += " " + more, keys += ", " + more;
  if (!body_extra.empty()) label += " " + body_extra;
  // Labels go into a CSV cell: no commas.
  std::replace(label.begin(), label.end(), ',', ';');
  label.erase(std::remove_if(label.begin(), label.end(), [](char c) { return c == '{' || c == '}'; }), label.end());
  return {"newmark", label, growth::newmark(keys), body_extra};
}

// Every setting measured at every resolution of --elements.
std::vector<Setting> grid() {
  std::vector<Setting> s;
  s.push_back(static_setting("1.0e-8", "0.2", "full"));  // the growth test's static path
  s.push_back(static_setting("1.0e-6", "0.2", "full"));
  s.push_back(static_setting("1.0e-10", "0.2", "full"));
  s.push_back(static_setting("1.0e-8", "0.05", "full"));
  s.push_back(static_setting("1.0e-8", "0.8", "full"));
  s.push_back(static_setting("1.0e-8", "0.2", "reuse"));
  for (const char* tol : {"1.0e-3", "1.0e-4", "1.0e-5"})
    for (const char* newton : {"full", "reuse"}) s.push_back(newmark_setting(newton, tol));
  // The integrator of scenes/paper/ring_in_rigid_sphere_contact.yaml.
  s.push_back(newmark_setting("reuse", "3.0e-4", "rho_infinity: 0.5"));
  // The beam's one per-element choice besides the resolution (it has no quadrature to choose).
  s.push_back(newmark_setting("reuse", "1.0e-4", "", "mass_matrix: consistent"));
  return s;
}

// The few settings also measured at the --large resolutions: the candidates for a sweep.
std::vector<Setting> large_grid() {
  return {static_setting("1.0e-8", "0.2", "full"), static_setting("1.0e-8", "0.8", "full"),
          newmark_setting("reuse", "1.0e-3"), newmark_setting("reuse", "1.0e-4"),
          newmark_setting("reuse", "3.0e-4", "rho_infinity: 0.5")};
}

// The reference: the static path with a tight Newton tolerance and half the arc length (at 128
// elements a quarter of it moves l* by 8e-6 and U_b by 5e-7).
Setting reference_setting() { return static_setting("1.0e-10", "0.1", "full"); }

struct Row {
  Setting setting;
  int elements = 0, reps = 0;
  price_list::RunResult run;
  double wall = 0, wall_min = 0, wall_max = 0;  // median, min, max over the repetitions
  std::string failure;                           // the run's error, when it stopped with one
};

Row measure(const Setting& s, int elements, int reps, double l_b) {
  Row r{s, elements, reps};
  std::vector<double> walls;
  for (int i = 0; i < reps; ++i) {
    try {
      r.run = price_list::run_to_contact(s.integrator, elements, l_b, s.body_extra);
    } catch (const std::exception& e) {  // a setting that fails is a row of the table too
      r.failure = e.what();
      std::replace(r.failure.begin(), r.failure.end(), ',', ';');
      std::replace(r.failure.begin(), r.failure.end(), '\n', ' ');
      r.run = {};
      std::fprintf(stderr, "%-8s %-58s %5d elements: failed: %s\n", s.method.c_str(), s.label.c_str(), elements, e.what());
      return r;
    }
    walls.push_back(r.run.wall);
  }
  std::sort(walls.begin(), walls.end());
  r.wall = walls[walls.size() / 2], r.wall_min = walls.front(), r.wall_max = walls.back();
  std::fprintf(stderr, "%-8s %-58s %5d elements: l* = %.6f, U_b(%.2f) = %.6g J, %5d steps, %5d factorizations, %.2f s\n",
               s.method.c_str(), s.label.c_str(), elements, r.run.l_star, l_b, r.run.bending, r.run.stats.steps,
               r.run.stats.factorizations, r.wall);
  return r;
}

std::vector<int> int_list(const std::string& text) {
  std::vector<int> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) v.push_back(std::atoi(item.c_str()));
  return v;
}

std::string read_first_line(const char* path, const char* prefix) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line.substr(line.find(':') + 1);
  return " unknown";
}

std::string load_average() {
  double l[3] = {0, 0, 0};
  if (getloadavg(l, 3) != 3) return "unknown";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", l[0], l[1], l[2]);
  return buf;
}

int usage(const char* why) {
  std::fprintf(stderr,
               "bench_price_list: %s\nusage: bench_price_list [--quick] [--out DIR] [--reps N] [--elements 64,128,...] "
               "[--large 4000,...] [--reference N] [--l-bending L] [--only TEXT] [--commit HASH]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = ".", commit = "unknown", command, only;
  int reps = 3, reference_elements = 0;
  std::vector<int> elements = {64, 128, 256, 512}, large = {1024};
  double l_b = 1.8;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--quick") elements = {64, 128}, reps = 1, large.clear(), reference_elements = 256;
    else if (a == "--out") dir = value();
    else if (a == "--reps") reps = std::max(1, std::atoi(value().c_str()));
    else if (a == "--elements") elements = int_list(value());
    else if (a == "--large") large = int_list(value());
    else if (a == "--reference") reference_elements = std::atoi(value().c_str());
    else if (a == "--l-bending") l_b = std::atof(value().c_str());
    else if (a == "--commit") commit = value();
    else if (a == "--only") only = value();
    else return usage(("unknown argument " + a).c_str());
  }
  if (elements.empty()) return usage("no --elements");
  for (int n : elements)
    if (n < 16 || n % 16) return usage("element counts must be multiples of 16 (the scene's supports sit at n/16 steps)");
  for (int n : large)
    if (n < 16 || n % 16) return usage("element counts must be multiples of 16 (the scene's supports sit at n/16 steps)");
  if (reference_elements == 0)  // twice the finest resolution of the table
    reference_elements = 2 * std::max(*std::max_element(elements.begin(), elements.end()),
                                      large.empty() ? 0 : *std::max_element(large.begin(), large.end()));
  if (const std::string failed = price_list::self_check(); !failed.empty()) {
    std::fprintf(stderr, "bench_price_list: self check failed: %s\n", failed.c_str());
    return 1;
  }
  const std::string load_start = load_average();
  const auto start = std::chrono::steady_clock::now();

  std::vector<Row> rows;
  // The reference first: a failure there makes the rest pointless.
  rows.push_back(measure(reference_setting(), reference_elements, 1, l_b));
  const Row reference = rows.front();
  if (reference.run.l_star == 0 || reference.run.bending == 0) {
    std::fprintf(stderr, "bench_price_list: the reference run reached no contact or not l = %g\n", l_b);
    return 1;
  }
  auto chosen = [&](const Setting& s) {  // --only: '|'-separated parts of "method label"
    if (only.empty()) return true;
    std::stringstream parts(only);
    for (std::string part; std::getline(parts, part, '|');)
      if (!part.empty() && (s.method + " " + s.label).find(part) != std::string::npos) return true;
    return false;
  };
  for (int n : elements)
    for (const Setting& s : grid())
      if (chosen(s)) rows.push_back(measure(s, n, reps, l_b));
  for (int n : large)
    for (const Setting& s : large_grid())
      if (chosen(s)) rows.push_back(measure(s, n, reps, l_b));

  const double EI = 1.0e9 * M_PI * std::pow(growth::kRadius, 4) / 4, R_f = 0.0095001;
  std::string csv =
      "method,setting,elements,repetitions,l_star,error_l_star,bending_at_l,error_bending,shape_rms_over_r,steps,"
      "rejected,newton_iterations,factorizations,wall_s,wall_min_s,wall_max_s,status\n";
  for (const Row& r : rows) {
    const bool contact = r.run.l_star > 0;
    const double shape = contact ? price_list::aligned_rms_distance(r.run.x, r.elements, reference.run.x,
                                                                    reference.elements) / growth::kRadius
                                 : NAN;
    auto cell = [](double v) { return std::isfinite(v) ? format_double(v) : std::string("nan"); };
    csv += r.setting.method + "," + r.setting.label + "," + std::to_string(r.elements) + "," + std::to_string(r.reps) +
           "," + cell(contact ? r.run.l_star : NAN) + "," + cell(contact ? std::fabs(r.run.l_star - reference.run.l_star) : NAN) +
           "," + cell(r.run.bending > 0 ? r.run.bending * R_f / EI : NAN) + "," +
           cell(r.run.bending > 0 ? std::fabs(r.run.bending / reference.run.bending - 1) : NAN) + "," + cell(shape) + "," +
           std::to_string(r.run.stats.steps) + "," + std::to_string(r.run.stats.rejected_steps) + "," +
           std::to_string(r.run.stats.newton_iterations) + "," + std::to_string(r.run.stats.factorizations) + "," +
           cell(r.failure.empty() ? r.wall : NAN) + "," + cell(r.failure.empty() ? r.wall_min : NAN) + "," +
           cell(r.failure.empty() ? r.wall_max : NAN) + "," + (r.failure.empty() ? std::string("ok") : "failed: " + r.failure) +
           "\n";
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const char* threads = std::getenv("OPENBLAS_NUM_THREADS");
  const std::string context =
      "command: " + command + "\ncommit: " + commit + "\ncpu:" + read_first_line("/proc/cpuinfo", "model name") +
      "\ncores: " + std::to_string(std::max(1, int(sysconf(_SC_NPROCESSORS_ONLN)))) +
      "\nload average at start (1, 5, 15 min): " + load_start + "\nload average at end: " + load_average() +
      "\nlinear solver: " + LinearSolver::backend_description() +
      "\nOPENBLAS_NUM_THREADS: " + (threads ? threads : "unset") + "\nrepetitions: " + std::to_string(reps) +
      "\nreference: static " + reference.setting.label + " at " + std::to_string(reference.elements) +
      " elements, l* = " + format_double(reference.run.l_star) + ", U_b R_f/EI at l = " + format_double(l_b) + ": " +
      format_double(reference.run.bending * R_f / EI) + "\nl for U_b: " + format_double(l_b) +
      "\ntotal time: " + format_double(total) + " s\n";
  make_directories(dir);
  write_file_atomic(dir + "/price_list.csv", csv);
  write_file_atomic(dir + "/price_list_context.txt", context);
  std::fprintf(stderr, "wrote %s/price_list.csv and price_list_context.txt in %.0f s\n%s", dir.c_str(), total, context.c_str());
  return 0;
}
