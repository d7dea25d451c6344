// Runs that must end clearly, through the `tendril` command: a singular static system is refused
// with the free rigid motion named (and a supported one still matches its closed form), a
// non-finite increment fails instead of being halved forever, an explicit step never passes
// t_end, and a run killed with SIGKILL resumes from its latest periodic checkpoint to the
// uninterrupted run's final state, to the bit.
#include <algorithm>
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
  // The final state (positions, velocities, accelerations, histories, counters, work) and the
  // final energies and probe values equal the uninterrupted run's, to the bit. (Rows the killed
  // run had not yet flushed to its CSV files are not recovered: the files hold the rows up to
  // the last flush and from the resume step on.)
  EXPECT_EQ(read(out / "checkpoint.txt"), read(whole / "checkpoint.txt"));
  EXPECT_EQ(last_row(read(out / "energy.csv")), last_row(read(whole / "energy.csv")));
  EXPECT_EQ(last_row(read(out / "probe.csv")), last_row(read(whole / "probe.csv")));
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
