// Price list of the ring growing in a rigid sphere (l = e^{2t}, sigma = 20, the default
// scene's ring): for every filament resolution and time-step tolerance, the wall time to the
// first self-contact and the error of its l* against the reference (the static path at the
// finest resolution). Wall times are medians over the repetitions, measured in this one run, so
// the ratios between rows are side by side. Output: price_list.csv.
//
//   bench_price_list [output folder] [repetitions] [elements ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <tendril/output.hpp>

#include "growth_contact.hpp"

namespace {

struct Row {
  std::string method, setting;  // setting: newton mode and error tolerance, space-separated
  int elements = 0;
  double l = 0, wall = 0;
  tendril::RunStats stats;
};

Row measure(const std::string& method, const std::string& setting, const std::string& integrator, int elements, int reps) {
  Row r{method, setting, elements};
  std::vector<double> walls;
  for (int i = 0; i < reps; ++i) {
    const auto c = tendril::growth::first_contact(integrator, elements);
    walls.push_back(c.wall);
    r.l = c.l;
    r.stats = c.stats;
  }
  std::sort(walls.begin(), walls.end());
  r.wall = walls[walls.size() / 2];
  std::fprintf(stderr, "%-8s %-28s %4d elements: l* = %.6f, %d steps, %d factorizations, %.2f s\n", method.c_str(),
               setting.c_str(), elements, r.l, r.stats.steps, r.stats.factorizations, r.wall);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  std::vector<int> elements;
  for (int i = 3; i < argc; ++i) elements.push_back(std::atoi(argv[i]));
  if (elements.empty()) elements = {64, 128, 256, 512};
  std::vector<Row> rows;
  for (int n : elements) {
    rows.push_back(measure("static", "arc_length", tendril::growth::kStatic, n, reps));
    for (const char* tol : {"1.0e-3", "1.0e-4", "1.0e-5"})
      for (const char* newton : {"full", "reuse"})
        rows.push_back(measure("newmark", std::string("newton ") + newton + " tolerance " + tol,
                               tendril::growth::newmark(std::string("newton: ") + newton + ", error_tolerance: " + tol), n,
                               reps));
  }
  // Reference: the static path at the finest resolution asked for.
  double reference = 0;
  for (const Row& r : rows)
    if (r.method == "static" && r.elements == elements.back()) reference = r.l;
  std::string csv = "method,setting,elements,l_star,error_l_star,steps,rejected,newton_iterations,factorizations,wall_s\n";
  for (const Row& r : rows)
    csv += r.method + "," + r.setting + "," + std::to_string(r.elements) + "," + tendril::format_double(r.l) + "," +
           tendril::format_double(std::abs(r.l - reference)) + "," + std::to_string(r.stats.steps) + "," +
           std::to_string(r.stats.rejected_steps) + "," + std::to_string(r.stats.newton_iterations) + "," +
           std::to_string(r.stats.factorizations) + "," + tendril::format_double(r.wall) + "\n";
  tendril::make_directories(dir);
  tendril::write_file_atomic(dir + "/price_list.csv", csv);
  std::fprintf(stderr, "wrote %s/price_list.csv (reference l* = %.6f, static path at %d elements)\n", dir.c_str(), reference,
               elements.back());
  return 0;
}
