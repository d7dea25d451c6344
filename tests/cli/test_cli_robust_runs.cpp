// Runs that must end clearly, through the `tendril` command: a singular static system is refused
// with the free rigid motion named (and a supported one still matches its closed form), a
// non-finite increment fails instead of being halved forever, an explicit step never passes
// t_end, and a run killed with SIGKILL resumes from its latest periodic checkpoint to the
// uninterrupted run's final state, to the bit.
#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <cmath>
#include <sstream>
#include <vector>

#include "cli_fixture.hpp"

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The last data row of a CSV file, split at commas.
std::vector<std::string> last_row(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::string> f;
  std::stringstream ls(last);
  for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
  return f;
}

// A straight beam of 8 elements along x, length 1, EI = 1, kGA = GA, tip load P along -y.
std::string beam(const std::string& fix, double EA, double P = 0.01) {
  const std::string ea = std::to_string(EA);
  return "bodies:\n  - name: beam\n    element: reissner_beam\n"
         "    section: {type: general, EA: " + ea + ", EI1: 1.0, EI2: 1.0, GJ: 1.0, kGA: " + ea + ", r: 0.01}\n"
         "    mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 8}\n"
         "    boundary: [{nodes: [0], fix: " + fix + "}]\n"
         "    loads: [{nodes: [8], force: [0, " + std::to_string(-P) + ", 0], scale: {type: linear, slope: 1}}]\n"
         "integrator: {type: static}\nobservers: [{type: probe, nodes: [8]}, {type: summary}]\n";
}

using RobustRuns = Cli;

// --- a static system with a free rigid motion: refused, the motion named ---
TEST_F(RobustRuns, FreeRigidMotionsAreRefusedAndNamed) {
  const std::string bar = "bodies:\n  - {name: b, element: truss, mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 4},\n"
                          "     material: {E: 1000}, section: {A: 1}, boundary: [{all: true, fix: [uy, uz]}],\n"
                          "     loads: [{nodes: [4], force: [1, 0, 0]}]}\nintegrator: {type: static}\n";
  struct Case {
    std::string scene, message;
  } cases[] = {
      {bar, "translation along x is not constrained"},
      // pinned with the rotation about z free: without the check it "converged" to the beam
      // swung through 90 degrees (rz = -1.5708 at the tip) and exited 0
      {beam("[ux, uy, uz, rx, ry]", 1e4), "rotation about the axis along z through (0, 0, 0) is not constrained"},
      {beam("[ux, uy, uz, ry, rz]", 1e4), "rotation about the axis along x through (0, 0, 0) is not constrained"},
      {beam("[ux, uy, uz]", 1e4),
       "rotation about the axis along x through (0, 0, 0), rotation about the axis along y through (0, 0, 0) and rotation "
       "about the axis along z through (0, 0, 0) are not constrained"},
      {beam("[uy, uz, rx, ry, rz]", 1e4), "translation along x is not constrained"},
  };
  for (const auto& c : cases) {
    const Result r = tendril("run '" + write("free.yaml", c.scene) + "' --quiet --out '" + (dir_ / "free").string() + "'");
    EXPECT_EQ(r.status, 1) << c.scene << r.output;
    EXPECT_TRUE(contains(r.output, "the stiffness matrix is singular: " + c.message)) << r.output;
  }
  EXPECT_TRUE(contains(read(dir_ / "free" / "summary.json"), "\"status\": \"failed\""));
}

TEST_F(RobustRuns, SupportedSystemsStillRunEvenWithLargeStiffnessContrasts) {
  // Clamped: tip deflection P L^3 / 3EI + P L / kGA (a 0.3 % deflection: linear to 1e-5). The
  // axial/bending contrast EA L^2 / EI goes from 1e4 to 1e10.
  for (double EA : {1e4, 1e7, 1e10}) {
    const fs::path out = dir_ / ("ok" + std::to_string(int(std::log10(EA))));
    const Result r = tendril("run '" + write("ok.yaml", beam("all", EA)) + "' --quiet --out '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::vector<std::string> row = last_row(read(out / "probe.csv"));
    ASSERT_GE(row.size(), 8u);
    const double uy = std::stod(row[7]), expected = -(0.01 / 3.0 + 0.01 / EA);
    EXPECT_NEAR(uy, expected, 1e-4 * std::fabs(expected)) << EA;
  }
}

// --- the static control node: decided at check, with file, line and key ---
TEST_F(RobustRuns, ControlNodesAreDecidedAtCheck) {
  auto scene = [](const std::string& control) {
    return "bodies:\n  - {name: b, element: truss, mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 2},\n"
           "     material: {E: 1}, section: {A: 1}, boundary: [{nodes: [0], fix: all}, {all: true, fix: [uy, uz]}],\n"
           "     loads: [{nodes: [2], force: [1, 0, 0], scale: {type: linear, slope: 1}}]}\n"
           "integrator:\n  type: static\n  method: displacement\n  control: " + control + "\n  stop: {displacement: 0.1}\n";
  };
  struct Case {
    std::string control, where, message;
  } cases[] = {
      {"{near: [1.0e200, 0, 0], dof: ux}", "ctl.yaml:8 (integrator.control.near)", "near"},
      {"{node: 7, dof: ux}", "ctl.yaml:8 (integrator.control.node)", "control.node 7 does not exist (the model has 3 nodes)"},
      {"{node: 1, dof: uy}", "ctl.yaml:8 (integrator.control.node)", "the control DOF uy of node 1 is constrained"},
      {"{node: 5, body: b, dof: ux}", "ctl.yaml:8 (integrator.control.node)", "control.node 5 is outside body 'b'"},
  };
  for (const auto& c : cases) {
    const Result r = tendril("check '" + write("ctl.yaml", scene(c.control)) + "'");
    EXPECT_EQ(r.status, 2) << c.control << r.output;
    EXPECT_TRUE(contains(r.output, c.where)) << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << r.output;
  }
  // A good control node checks and runs: u = 0.1 reached at the free end.
  const Result ok = tendril("run '" + write("ok.yaml", scene("{node: 2, dof: ux}") + "observers: [{type: summary}]\n") +
                            "' --quiet --out '" + (dir_ / "ok").string() + "'");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_TRUE(contains(read(dir_ / "ok" / "summary.json"), "stop.displacement reached"));
}

// --- the pinched hemisphere with the default static settings ---
// MacNeal & Harder (1985) / Belytschko et al. (1985): hemisphere R = 10, h = 0.04,
// E = 6.825e7, nu = 0.3, free equator, four radial point loads F = 2 on it, alternately
// inward (x) and outward (y); radial displacement under the load 0.0924 (linear). Here 0.5 %
// of the load (the run that once cut its step to 1/256), far in the linear range. Mesh: the
// four upper faces of an octahedron, each cut into n^2 triangles and projected onto the sphere
// (load points and equator points at 45 degrees are nodes; valence 4 at the pole and the load
// points). Rigid motions are held where the load pattern's symmetry makes the displacement
// vanish: the pole (all), uy at (R, 0, 0), uz at the equator nodes at 45 and 135 degrees.
std::string hemisphere_obj(int n) {
  const double R = 10.0;
  std::vector<std::array<double, 3>> v;
  std::map<std::array<long long, 3>, int> index;
  std::string faces;
  auto node = [&](const std::array<double, 3>& p) {
    const std::array<long long, 3> key{std::llround(p[0] * 1e9), std::llround(p[1] * 1e9), std::llround(p[2] * 1e9)};
    auto [it, fresh] = index.emplace(key, int(v.size()));
    if (fresh) v.push_back(p);
    return it->second + 1;
  };
  const double axes[4][3] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  for (int q = 0; q < 4; ++q) {
    const double* A = axes[q];
    const double* B = axes[(q + 1) % 4];
    auto point = [&](int i, int j) {
      std::array<double, 3> p;
      for (int k = 0; k < 3; ++k) p[k] = (n - i - j) * A[k] / n + i * B[k] / n + (k == 2 ? double(j) / n : 0.0);
      const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      for (double& c : p) c *= R / l;
      return node(p);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n - j; ++i) {
        const int a = point(i, j), b = point(i + 1, j), c = point(i, j + 1);
        faces += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
        if (i + j + 1 < n) faces += "f " + std::to_string(b) + " " + std::to_string(point(i + 1, j + 1)) + " " + std::to_string(c) + "\n";
      }
  }
  std::string text;
  char line[96];
  for (const auto& p : v) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    text += line;
  }
  return text + faces;
}

TEST_F(RobustRuns, PinchedHemisphereConvergesWithDefaultsToThePublishedDisplacement) {
  const double F = 0.005 * 2.0, reference = 0.0924;
  double u[2] = {0, 0};
  const int meshes[2] = {16, 32};
  for (int m = 0; m < 2; ++m) {
    const int n = meshes[m];
    write("hemi.obj", hemisphere_obj(n));
    const std::string f = std::to_string(F), a = std::to_string(10.0 / std::sqrt(2.0));
    const std::string scene =
        "bodies:\n  - name: hemi\n    element: loop_shell\n    mesh: {generator: obj_triangles, file: hemi.obj}\n"
        "    material: {E: 6.825e7, nu: 0.3}\n    thickness: 0.04\n    boundary:\n"
        "      - {near: [0, 0, 10], fix: all}\n      - {near: [10, 0, 0], fix: [uy]}\n"
        "      - {near: [" + a + ", " + a + ", 0], fix: [uz]}\n      - {near: [-" + a + ", " + a + ", 0], fix: [uz]}\n"
        "    loads:\n"
        "      - {near: [10, 0, 0], force: [-" + f + ", 0, 0], scale: {type: linear, slope: 1}}\n"
        "      - {near: [-10, 0, 0], force: [" + f + ", 0, 0], scale: {type: linear, slope: 1}}\n"
        "      - {near: [0, 10, 0], force: [0, " + f + ", 0], scale: {type: linear, slope: 1}}\n"
        "      - {near: [0, -10, 0], force: [0, -" + f + ", 0], scale: {type: linear, slope: 1}}\n"
        "integrator: {type: static}\n"
        "observers: [{type: probe, near: [[10, 0, 0], [0, 10, 0]]}, {type: summary}]\n";
    const fs::path out = dir_ / ("hemi" + std::to_string(n));
    const Result r = tendril("run '" + write("hemi.yaml", scene) + "' --quiet --out '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string summary = read(out / "summary.json");
    auto number = [&](const std::string& key) {
      const std::size_t p = summary.find("\"" + key + "\": ");
      return p == std::string::npos ? -1.0 : std::stod(summary.substr(p + key.size() + 4));
    };
    // Default settings: no rejected step, at most 3 Newton iterations per step (the initial
    // state's included), where the residual line search once stalled at 15.
    EXPECT_EQ(number("rejected_steps"), 0) << summary;
    EXPECT_LE(number("newton_iterations"), 3 * (number("steps") + 1)) << summary;
    const std::vector<std::string> row = last_row(read(out / "probe.csv"));
    ASSERT_GE(row.size(), 15u);
    const double inward = -std::stod(row[6]) / (F / 2.0), outward = std::stod(row[13]) / (F / 2.0);
    EXPECT_NEAR(inward, outward, 1e-3 * inward) << "the two load points see the same radial displacement";
    u[m] = inward;
    std::printf("pinched hemisphere n = %d (%d triangles): radial displacement %.5f for F = 2 (published %.4f)\n", n,
                4 * n * n, inward, reference);
  }
  // Measured 0.09409 (n = 16) and 0.09357 (n = 32): 1.3 % above the published value, with a
  // change of 0.55 % between the meshes (the discretisation error's size).
  EXPECT_NEAR(u[1], reference, 0.02 * reference);
  EXPECT_NEAR(u[0], u[1], 0.01 * u[1]);
}

TEST_F(RobustRuns, ShellWithAFreeRotationIsRefused) {
  // The hemisphere above without the support that holds its rotation about the z axis: the
  // loads are symmetric, so a solve would hand back the right deformation plus an arbitrary
  // twist (a shell whose ties left one rigid mode free gave 0.070, 0.140, 0.075 for 0.093).
  write("hemi.obj", hemisphere_obj(8));
  const std::string a = std::to_string(10.0 / std::sqrt(2.0));
  const std::string scene =
      "bodies:\n  - name: hemi\n    element: loop_shell\n    mesh: {generator: obj_triangles, file: hemi.obj}\n"
      "    material: {E: 6.825e7, nu: 0.3}\n    thickness: 0.04\n    boundary:\n"
      "      - {near: [0, 0, 10], fix: all}\n"
      "      - {near: [" + a + ", " + a + ", 0], fix: [uz]}\n      - {near: [-" + a + ", " + a + ", 0], fix: [uz]}\n"
      "    loads:\n      - {near: [10, 0, 0], force: [-0.01, 0, 0]}\n      - {near: [-10, 0, 0], force: [0.01, 0, 0]}\n"
      "integrator: {type: static}\n";
  const Result r = tendril("run '" + write("twist.yaml", scene) + "' --quiet --out '" + (dir_ / "twist").string() + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "the stiffness matrix is singular: rotation about the axis along z through (0, 0, 0) is not constrained"))
      << r.output;
}

// --- an increment that overflowed: a clear failure, not an endless cut-back ---
TEST_F(RobustRuns, NonFiniteIncrementsFailTheRun) {
  // dR/dt = 1e300 on a bar of E = 1e-300: the tangent displacement per unit t overflows, and so
  // does the arc length; halving inf gave inf again, forever.
  const std::string scene =
      "bodies:\n  - {name: b, element: truss, mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 2},\n"
      "     material: {E: 1.0e-300}, section: {A: 1}, boundary: [{nodes: [0], fix: all}, {all: true, fix: [uy, uz]}],\n"
      "     loads: [{nodes: [2], force: [1.0e300, 0, 0], scale: {type: linear, slope: 1}}]}\n"
      "integrator: {type: static, method: arc_length}\nobservers: [{type: summary}]\n";
  const Result r = tendril("run '" + write("arc.yaml", scene) + "' --quiet --out '" + (dir_ / "arc").string() + "'", "timeout 60");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "static (arc_length): the first increment is inf (not finite)")) << r.output;
  const std::string s = read(dir_ / "arc" / "summary.json");
  EXPECT_TRUE(contains(s, "\"status\": \"failed\"")) << s;
}

// --- explicit: an estimated stable step longer than the whole span ---
TEST_F(RobustRuns, ExplicitStepNeverPassesTheEndTime) {
  // c = sqrt(E / rho) = 31.6, element 0.25: stable step about 2 / (2 c / 0.25) = 7.9e-3 > t_end.
  const std::string scene =
      "bodies:\n  - {name: b, element: truss, mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 4},\n"
      "     material: {E: 1000, density: 1}, section: {A: 1}, boundary: [{nodes: [0], fix: all}, {all: true, fix: [uy, uz]}]}\n"
      "integrator: {type: explicit, t_end: 1.0e-3}\nobservers: [{type: energy}]\n";
  const Result r = tendril("run '" + write("short.yaml", scene) + "' --out '" + (dir_ / "short").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "after 1 steps")) << r.output;
  const std::vector<std::string> row = last_row(read(dir_ / "short" / "energy.csv"));
  ASSERT_GE(row.size(), 2u);
  EXPECT_EQ(row[0], "1");
  EXPECT_EQ(row[1], "0.001");  // exactly t_end
}

// --- SIGKILL in the middle of a run, resumed from the newest periodic checkpoint ---
void kill_and_resume(const fs::path& dir, const std::string& scene_text, const std::string& name) {
  const fs::path scene = dir / (name + ".yaml");
  std::ofstream(scene) << scene_text;
  const fs::path out = dir / (name + "_killed"), whole = dir / (name + "_whole");
  // Killed as soon as a periodic checkpoint (every 500 steps, the newest 2 kept) exists.
  const std::string script = "'" TENDRIL_EXE "' run '" + scene.string() + "' --quiet --out '" + out.string() +
                             "' & pid=$!; for i in $(seq 6000); do compgen -G '" + out.string() +
                             "/checkpoint.0*.txt' > /dev/null && break; sleep 0.01; done; kill -KILL $pid; wait $pid; echo rc=$?";
  std::ofstream(dir / "kill.sh") << script << "\n";
  FILE* p = popen(("bash '" + (dir / "kill.sh").string() + "' 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  pclose(p);
  ASSERT_TRUE(contains(output, "rc=137")) << output;  // killed, not finished
  ASSERT_FALSE(fs::exists(out / "checkpoint.txt"));   // the stop checkpoint was never written
  std::vector<std::string> periodic;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("checkpoint.", 0) == 0 && f.size() == std::string("checkpoint.000000.txt").size()) periodic.push_back(f);
  }
  std::sort(periodic.begin(), periodic.end());
  ASSERT_FALSE(periodic.empty());
  EXPECT_LE(periodic.size(), 2u) << "checkpoint_keep: 2";
  Result r = tendril("run '" + scene.string() + "' --quiet --out '" + out.string() + "' --set integrator.resume_from='" +
                     (out / periodic.back()).string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  r = tendril("run '" + scene.string() + "' --quiet --out '" + whole.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  // The final state (positions, velocities, accelerations, histories, counters, work) equals
  // the uninterrupted run's, to the bit, and so do the whole energy and probe files: observers
  // write what they have before every periodic checkpoint, so no row is missing.
  EXPECT_EQ(read(out / "checkpoint.txt"), read(whole / "checkpoint.txt"));
  EXPECT_EQ(last_row(read(out / "energy.csv")), last_row(read(whole / "energy.csv")));
  EXPECT_EQ(read(out / "energy.csv"), read(whole / "energy.csv"));
  EXPECT_EQ(read(out / "probe.csv"), read(whole / "probe.csv"));
  EXPECT_TRUE(contains(read(out / "checkpoint.txt"), "scalar:work_external")) << "the energy budget is part of the state";
}

const char* kBar = R"(bodies:
  - name: bar
    element: truss
    mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 4}
    material: {E: 1000, density: 1}
    section: {A: 1}
    boundary:
      - {nodes: [0], fix: all}
      - {all: true, fix: [uy, uz]}
    loads:
      - {nodes: [4], force: [1, 0, 0]}
observers: [{type: energy}, {type: probe, nodes: [4]}]
)";

TEST_F(RobustRuns, KilledNewmarkRunResumesFromItsPeriodicCheckpointToTheBit) {
  kill_and_resume(dir_, std::string(kBar) +
                                   "integrator: {type: newmark, dt: 0.05, t_end: 1500, adaptive: false, "
                                   "checkpoint_every: {steps: 500}, checkpoint_keep: 2}\n",
                  "newmark");
}

TEST_F(RobustRuns, KilledExplicitRunResumesFromItsPeriodicCheckpointToTheBit) {
  kill_and_resume(dir_, std::string(kBar) +
                                   "integrator: {type: explicit, t_end: 150, checkpoint_every: {steps: 500}, checkpoint_keep: 2}\n",
                  "explicit");
}

}  // namespace
