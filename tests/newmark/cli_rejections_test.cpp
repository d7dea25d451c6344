// A run of rejected steps through the command line: every attempt of the rod below fails
// (one Newton iteration cannot converge), so dt is halved down to dt_min. The run fails with
// exit 1 and a message naming dt_min and the last failure (with the node where the residual is
// largest); the rejections within the same second appear as one log line.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;
};

Result run(const std::string& args) {
  Result r;
  FILE* p = popen(("'" TENDRIL_EXE "' " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

TEST(NewmarkCli, ARunOfRejectionsFailsWithOneLogLinePerSecond) {
  const fs::path dir = fs::path(TENDRIL_TEST_OUTPUT) / "cli_rejections";
  fs::create_directories(dir);
  const fs::path scene = dir / "rod.yaml";
  std::ofstream(scene) << R"(bodies:
  - name: rod
    element: reissner_beam
    mesh: {generator: line, start: [-0.5, 0, 0], end: [0.5, 0, 0], elements: 4}
    section: {type: general, EA: 1.0e4, EI1: 100, EI2: 100, GJ: 100, kGA: 1.0e4, rhoA: 1.0, rhoI: 0.02}
integrator: {type: newmark, initial: {angular_velocity: [3, 0, 6.283185307179586]}, dt: 0.01, dt_min: 0.001,
             max_iterations: 1, tolerance: 1.0e-12, increment_tolerance: 0}
)";
  const auto start = std::chrono::steady_clock::now();
  const Result r = run("run '" + scene.string() + "' --out '" + (dir / "out").string() + "'");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("below dt_min"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no convergence in 1 Newton iterations"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" at body 'rod' node "), std::string::npos) << "names where the residual is largest: " << r.output;
  int lines = 0;
  for (std::size_t at = 0; (at = r.output.find(") rejected: ", at)) != std::string::npos; ++at) ++lines;
  EXPECT_GE(lines, 1) << r.output;
  if (seconds < 1.0) EXPECT_EQ(lines, 1) << r.output;  // four rejections, one line
}

}  // namespace
