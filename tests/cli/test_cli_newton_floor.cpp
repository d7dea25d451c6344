// Newton's residual has a round-off floor: a force is computed from positions rounded to
// ulp(x), so it rounds by its stiffness times that. The paper's filament at 4000 elements has
// an axial stiffness 2EA/L of 7e7 N/m a node, and its residual cannot fall below ~1e-9 N,
// where the growth's force scale of ~1e-5 N and the tolerance 1e-8 ask for 1e-13 N. Newton
// must stop there (newmark_step.cpp, residual_floor) instead of running to max_iterations and
// rejecting the step: before the floor was estimated from the tangent, this run (OpenBLAS on
// one thread, as the benchmarks run) rejected 6 steps after 12 iterations each (25 steps, 162
// Newton iterations; now 14 and 62). Where the rounding falls differs with the BLAS threads: on
// two, the same run happened to converge within the old band.
#include <regex>
#include <sstream>
#include <vector>

#include "cli_fixture.hpp"

namespace {

class NewtonFloor : public Cli {};

TEST_F(NewtonFloor, ALongStiffFilamentConvergesAtItsFloorInsteadOfRejectingSteps) {
  const Result r = tendril("run '" TENDRIL_SOURCE_DIR "/scenes/paper/ring_in_sheet.yaml' --out '" + (dir_ / "out").string() +
                           "' --set level=2 --set resolution=4000 --set l_end=1.0015 --set integrator.log_newton=true",
                           "OPENBLAS_NUM_THREADS=1");
  ASSERT_EQ(r.status, 0) << r.output.substr(0, 4000);
  EXPECT_FALSE(contains(r.output, "rejected: no convergence")) << r.output.substr(0, 20000);

  // Each step that stopped at the floor: its last residual lay above what 100 x the tolerance
  // (1e-8, the default) of its force scale admits, so only the estimated floor let it stop,
  // and below the estimate.
  const std::regex iteration(R"(iteration \d+ residual ([0-9.e+-]+) scale ([0-9.e+-]+))");
  const std::regex floor(R"(round-off floor \(estimated ([0-9.e+-]+)\))");
  // And it stops at the first iterate whose residual is within what rounding the positions
  // leaves (a quarter of the estimate): the iterations after it only reshuffle round-off (the
  // rule that waited for two stalled iterations ran two more in nearly every step).
  const std::regex step_iteration(R"(t = ([0-9.e+-]+) iteration (\d+) residual)");
  std::istringstream lines(r.output);
  double residual = -1, scale = -1;
  std::vector<double> step_residuals;  // iterations 1, 2, ... of the current step
  int at_floor = 0, beyond_band = 0, ran_on = 0;
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, iteration)) {
      residual = std::stod(m[1]), scale = std::stod(m[2]);
      std::smatch k;
      if (std::regex_search(line, k, step_iteration) && k[2] == "0") step_residuals.clear();
      else step_residuals.push_back(residual);
    } else if (std::regex_search(line, m, floor)) {
      ++at_floor;
      const double estimate = std::stod(m[1]);
      EXPECT_LE(residual, estimate) << line;
      if (residual > 100 * 1e-8 * scale) ++beyond_band;
      for (std::size_t i = 0; i + 1 < step_residuals.size(); ++i) ran_on += step_residuals[i] <= 0.25 * estimate;
    }
  }
  EXPECT_GE(at_floor, 5) << r.output.substr(0, 20000);
  EXPECT_GE(beyond_band, 5) << "the old band alone would have accepted these: " << r.output.substr(0, 20000);
  EXPECT_EQ(ran_on, 0) << "iterations went on below the rounding of the positions: " << r.output.substr(0, 20000);
}

}  // namespace
