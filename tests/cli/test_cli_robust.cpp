// What a careless or hostile scene meets, through the `tendril` command as a user runs it: one
// test per class of problem. Bad input is exit 2 with file:line (key), decided by `check`;
// output stays inside the output folder; a run stopped early exits 4 and says so in
// summary.json; a resumed run's files hold the whole history; no binary has an empty RUNPATH
// entry; plugin folders others can write to are refused.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "cli_fixture.hpp"

namespace {

// A bar along x, 1 element; `extra` goes inside the body's map.
std::string bar(const std::string& extra = "", const std::string& rest = "integrator: {type: static}\n") {
  return "bodies:\n  - {name: b, element: truss, mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 1},\n"
         "     material: {E: 1}, section: {A: 1}" +
         extra + "}\n" + rest;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Steps (first CSV column) of every data row.
std::vector<int> steps_of(const std::string& csv) {
  std::vector<int> s;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (!line.empty()) s.push_back(std::stoi(line.substr(0, line.find(','))));
  return s;
}

// A 4-element bar with mass, fixed at x = 0 and pushed at x = 1: 20 Newmark steps of 0.05 to t = 1.
const char* kDynamic = R"(bodies:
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
integrator: {type: newmark, dt: 0.05, t_end: 1, adaptive: false}
observers: [{type: energy}, {type: probe, nodes: [4]}, {type: quantities}, {type: dynamics}, {type: vtk}, {type: summary}]
)";

using Robust = Cli;

// --- selections that find nothing: exit 2 at `check`, with the key ---
TEST_F(Robust, NearPointsThatAreNearNothingAreInputErrorsAtCheck) {
  struct Case {
    std::string text, key;
  } cases[] = {
      {bar(", boundary: [{near: [1.0e200, 0, 0], fix: all}]"), "(bodies.0.boundary.0.near)"},
      {bar(", loads: [{near: [0, 1.0e200, 0], force: [1, 0, 0]}]"), "(bodies.0.loads.0.near)"},
      {bar("", "integrator: {type: static}\nobservers: [{type: probe, near: [[1.0e200, 0, 0]]}]\n"), "(observers.0.near)"},
      {bar(", boundary: [{near: [5, 0, 0], fix: all}]") +
           "ties:\n  - slave: {body: b, near: [0, 0, 0], dof: ux}\n    masters: [{body: b, near: [3, 0, 0]}]\n",
       "(bodies.0.boundary.0.near)"},
      {bar(", boundary: [{nodes: [], fix: all}]"), "(bodies.0.boundary.0.nodes)"},
  };
  for (const auto& c : cases) {
    const Result r = tendril("check '" + write("near.yaml", c.text) + "'");
    EXPECT_EQ(r.status, 2) << c.text << r.output;
    EXPECT_TRUE(contains(r.output, "near.yaml:")) << r.output;
    EXPECT_TRUE(contains(r.output, c.key)) << r.output;
  }
  // control.near is resolved when the run starts; still exit 2 with the key.
  const Result r = tendril("run '" + write("ctl.yaml", bar(", boundary: [{nodes: [0], fix: all}]",
                                                           "integrator: {type: static, method: displacement, "
                                                           "control: {near: [1.0e200, 0, 0], dof: ux}, stop: {displacement: 0.1}}\n")) +
                           "' --quiet --out '" + (dir_ / "o").string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "(integrator.control.near)")) << r.output;
}

// --- integers: checked against int, the type every plugin uses, not int64 ---
TEST_F(Robust, IntegersBeyondIntAreRefusedNotCut) {
  const std::string big = "4294967296";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {bar("", "integrator: {type: static}\nobservers: [{type: energy, every: " + big + "}]\n"), "(observers.0.every)"},
      {bar("", "integrator: {type: static, steps: " + big + "}\n"), "(integrator.steps)"},
      {bar("", "integrator: {type: static, max_steps: " + big + "}\n"), "(integrator.max_steps)"},
      {bar("", "integrator: {type: static, desired_iterations: 4294967295}\n"), "(integrator.desired_iterations)"},
      {bar("", "integrator: {type: static, control: {node: 2147483648, dof: ux}}\n"), "(integrator.control.node)"},
      {bar("", "integrator: {type: newmark, dt: 0.1, max_steps: " + big + "}\n"), "(integrator.max_steps)"},
      {"bodies:\n  - {name: r, element: truss, mesh: {generator: ring, radius: 1, elements: " + big +
           "}, material: {E: 1}, section: {A: 1}}\nintegrator: {type: static}\n",
       "(bodies.0.mesh.elements)"},
  };
  for (const auto& [text, key] : cases) {
    const Result r = tendril("check '" + write("int.yaml", text) + "'");
    EXPECT_EQ(r.status, 2) << text << r.output;
    EXPECT_TRUE(contains(r.output, key)) << r.output;
  }
}

// --- settings that would make a loop spin forever ---
TEST_F(Robust, StepsTooSmallToAdvanceTimeAreRefused) {
  const std::string dyn = ", material: {E: 1, density: 1}";
  for (const std::string integ : {"{type: newmark, dt: 5.0e-324}", "{type: newmark, dt: 0.1, dt_min: 1.0e-300, t_end: 1}",
                                  "{type: explicit, dt: 1.0e-17, t_end: 1}"}) {
    const std::string text = "bodies:\n  - {name: b, element: truss, mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], "
                             "elements: 1}, material: {E: 1, density: 1}, section: {A: 1}}\nintegrator: " + integ + "\n";
    const Result r = tendril("check '" + write("dt.yaml", text) + "'");
    EXPECT_EQ(r.status, 2) << integ << r.output;
    EXPECT_TRUE(contains(r.output, "(integrator.dt")) << r.output;
    EXPECT_TRUE(contains(r.output, "too small to advance the time")) << r.output;
  }
  const Result r = tendril("check '" + write("it.yaml", bar("", "integrator: {type: static, desired_iterations: 21}\n")) + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "(integrator.desired_iterations)")) << r.output;
}

// --- what a plugin factory decides from the scene is bad input, not a failed run ---
TEST_F(Robust, FactoryErrorsAreInputErrorsWithTheirKey) {
  write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n");
  const std::string shell = "element: loop_shell, material: {E: 1, nu: 0.3}, thickness: 0.01";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bodies:\n  - {name: b, element: truss, mesh: {generator: explicit, nodes: [[0, 0, 0], [1, 0, 0]], cells: [[0, 0]]}, "
       "material: {E: 1}, section: {A: 1}}\nintegrator: {type: static}\n",
       "(bodies.0.mesh.cells)"},
      {"bodies:\n  - {name: b, element: truss, mesh: {generator: explicit, nodes: [[0, 0, 0], [0, 0, 0]], cells: [[0, 1]]}, "
       "material: {E: 1}, section: {A: 1}}\nintegrator: {type: static}\n",
       "(bodies.0.element)"},
      {"bodies:\n  - {name: s, " + shell +
           ", mesh: {generator: explicit, nodes: [[0, 0, 0], [1, 0, 0]], cells: [[0, 1]]}}\nintegrator: {type: static}\n",
       "(bodies.0.element)"},
      {"bodies:\n  - {name: s, " + shell + ", mesh: {generator: obj_triangles, file: bad.obj}}\nintegrator: {type: static}\n",
       "(bodies.0.mesh.file)"},
  };
  for (const auto& [text, key] : cases) {
    const Result r = tendril("check '" + write("factory.yaml", text) + "'");
    EXPECT_EQ(r.status, 2) << text << r.output;
    EXPECT_TRUE(contains(r.output, "factory.yaml:2 " + key)) << r.output;
    EXPECT_FALSE(contains(r.output, "run failed")) << r.output;
  }
}

// --- bounded work and memory ---
TEST_F(Robust, InputSizesAreBounded) {
  // Mesh files a scene names: regular files only (a device grows forever, a FIFO blocks).
  for (const std::string dev : {"/dev/zero", "/dev/stdin"}) {
    const std::string text = "bodies:\n  - {name: p, element: truss, mesh: {generator: polyline, file: " + dev +
                             "}, material: {E: 1}, section: {A: 1}}\nintegrator: {type: static}\n";
    const Result r = tendril("check '" + write("dev.yaml", text) + "' < /dev/null");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "not a regular file")) << r.output;
  }
  // 20,000 aliases of an `all: true` entry on a 1000-element line: refused by the selection
  // budget (16 entries per node plus 100000), not expanded into 20 million loads.
  std::string text = "bodies:\n  - {name: b, element: truss, mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], "
                     "elements: 1000}, material: {E: 1}, section: {A: 1}, boundary: [{nodes: [0], fix: all}],\n"
                     "     loads: [&L {all: true, force: [1, 0, 0]}";
  for (int i = 0; i < 20000; ++i) text += ", *L";
  text += "]}\nintegrator: {type: static}\n";
  const Result r = tendril("check '" + write("alias.yaml", text) + "'");
  EXPECT_EQ(r.status, 2) << r.output.substr(0, 400);
  EXPECT_TRUE(contains(r.output, "more than the limit")) << r.output.substr(0, 400);
  // Nested aliases ("billion laughs") are refused before anything walks them.
  std::string laughs = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 9; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) laughs += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    laughs += "]\n";
  }
  const Result l = tendril("check '" + write("laughs.yaml", laughs + bar()) + "'");
  EXPECT_EQ(l.status, 2) << l.output.substr(0, 400);
  EXPECT_TRUE(contains(l.output, "YAML nodes")) << l.output.substr(0, 400);
}

// --- output names: one file per body, and inside the output folder ---
TEST_F(Robust, OutputNamesAreUniqueAndStayInsideTheOutputFolder) {
  const std::string two = "bodies:\n"
                          "  - {name: a/b, element: truss, mesh: {generator: line, start: [0, 0, 0], end: [1, 0, 0], elements: 1}, "
                          "material: {E: 1}, section: {A: 1}}\n"
                          "  - {name: a_b, element: truss, mesh: {generator: line, start: [0, 1, 0], end: [1, 1, 0], elements: 1}, "
                          "material: {E: 1}, section: {A: 1}}\nintegrator: {type: static}\n";
  Result r = tendril("check '" + write("names.yaml", two) + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "names.yaml:2 (bodies.0.name)")) << r.output;
  const std::string outside = (dir_ / "outside").string();
  for (const std::string& obs : std::vector<std::string>{"{type: energy, file: '" + outside + ".csv'}", "{type: probe, nodes: [0], file: ../x.csv}",
                                "{type: summary, file: a/../../x.json}", "{type: vtk, folder: '" + outside + "'}",
                                "{type: vtk, folder: ../vtk}", "{type: quantities, file: ''}"}) {
    r = tendril("run '" + write("obs.yaml", bar("", "integrator: {type: static}\nobservers: [" + obs + "]\n")) + "' --quiet --out '" +
                (dir_ / "out").string() + "'");
    EXPECT_EQ(r.status, 2) << obs << r.output;
    EXPECT_TRUE(contains(r.output, "output stays inside the output folder")) << r.output;
  }
  EXPECT_FALSE(fs::exists(outside + ".csv"));
  EXPECT_FALSE(fs::exists(outside));
  EXPECT_FALSE(fs::exists(dir_ / "x.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "vtk"));
}

// --- how a run ended: finished 0, stopped / incomplete 4, with summary.json saying so ---
TEST_F(Robust, RunsEndedBeforeTheirEndExitFourAndSaySo) {
  const fs::path out = dir_ / "steps";
  const Result r = tendril("run '" + write("dyn.yaml", kDynamic) + "' --quiet --out '" + out.string() +
                           "' --set integrator.max_steps=5");
  EXPECT_EQ(r.status, 4) << r.output;
  const std::string s = read(out / "summary.json");
  EXPECT_TRUE(contains(s, "\"status\": \"incomplete\"")) << s;
  EXPECT_TRUE(contains(s, "\"success\": false")) << s;
  EXPECT_TRUE(contains(s, "max_steps reached")) << s;

  // SIGTERM while running: stopped after the current step.
  const fs::path out2 = dir_ / "term";
  const std::string script = "'" TENDRIL_EXE "' run '" + (dir_ / "dyn.yaml").string() + "' --quiet --out '" + out2.string() +
                             "' --set integrator.t_end=1.0e4 & pid=$!; "
                             "for i in $(seq 600); do grep -q running '" + (out2 / "summary.json").string() +
                             "' 2>/dev/null && break; sleep 0.05; done; kill -TERM $pid; wait $pid; echo rc=$?";
  FILE* p = popen(("bash '" + write("term.sh", script + "\n") + "' 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  pclose(p);
  EXPECT_TRUE(contains(output, "rc=4")) << output;
  const std::string s2 = read(out2 / "summary.json");
  EXPECT_TRUE(contains(s2, "\"status\": \"stopped\"")) << s2;
  EXPECT_TRUE(contains(s2, "stopped by signal 15")) << s2;

  // A run that reaches t_end: 0, "finished".
  const Result f = tendril("run '" + (dir_ / "dyn.yaml").string() + "' --quiet --out '" + (dir_ / "fin").string() + "'");
  EXPECT_EQ(f.status, 0) << f.output;
  EXPECT_TRUE(contains(read(dir_ / "fin" / "summary.json"), "\"status\": \"finished\""));
}

// --- a resumed run's outputs are the whole history ---
TEST_F(Robust, ResumingIntoTheSameFolderKeepsTheHistory) {
  const std::string scene = write("dyn.yaml", kDynamic);
  const fs::path out = dir_ / "run";
  Result r = tendril("run '" + scene + "' --quiet --out '" + out.string() + "' --set integrator.max_steps=10");
  ASSERT_EQ(r.status, 4) << r.output;
  r = tendril("run '" + scene + "' --quiet --out '" + out.string() + "' --set integrator.resume_from='" +
              (out / "checkpoint.txt").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<int> all(21);
  for (int i = 0; i <= 20; ++i) all[i] = i;
  for (const char* f : {"energy.csv", "probe.csv", "quantities.csv", "dynamics.csv"}) EXPECT_EQ(steps_of(read(out / f)), all) << f;
  // ... the uninterrupted run writes the same rows.
  r = tendril("run '" + scene + "' --quiet --out '" + (dir_ / "whole").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(read(out / "probe.csv"), read(dir_ / "whole" / "probe.csv"));
  {
    // The energy budget continues to the bit. (The resume step's row is the resumed run's
    // initial state: no Newton iterations or error estimate of its own, so those two columns
    // are left out.)
    auto budget = [](const std::string& csv) {
      std::vector<std::string> rows;
      std::stringstream in(csv);
      for (std::string line; std::getline(in, line);) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
        if (f.size() >= 9) rows.push_back(f[0] + "," + f[1] + "," + f[2] + "," + f[4] + "," + f[5] + "," + f[6] + "," + f[7] + "," + f[8]);
      }
      return rows;
    };
    EXPECT_EQ(budget(read(out / "dynamics.csv")), budget(read(dir_ / "whole" / "dynamics.csv")));
  }
  const std::string pvd = read(out / "vtk" / "bar.pvd");
  std::set<std::string> files;
  const std::regex file_attribute("file=\"([^\"]+)\"");
  for (std::sregex_iterator it(pvd.begin(), pvd.end(), file_attribute), end; it != end; ++it)
    files.insert((*it)[1]);
  EXPECT_EQ(files.size(), 21u) << pvd;
  EXPECT_TRUE(files.count("bar_000000.vtu") && files.count("bar_000010.vtu") && files.count("bar_000020.vtu")) << pvd;
}

// The order parameters of a ring resumed into its folder are the uninterrupted run's, row for
// row: the rows before the resume step are kept, and 1 - S (computed on every 7th observation)
// falls on the same observations. Full Newton, so the run resumes to the bit.
TEST_F(Robust, ResumingIntoTheSameFolderKeepsTheOrderParameters) {
  const std::string scene = TENDRIL_SOURCE_DIR "/scenes/paper/ring_in_rigid_sphere_contact.yaml";
  const std::string settings = " --quiet --set resolution=32 --set l_end=1.2 --set integrator.newton=full"
                               " --set observers.1.every=1 --set observers.1.chirality.every=7"
                               " --set observers.1.compute.chirality=true --set observers.1.compute.phase=true";
  const fs::path out = dir_ / "ring";
  Result r = tendril("run '" + scene + "' --out '" + out.string() + "'" + settings + " --set integrator.max_steps=30");
  ASSERT_EQ(r.status, 4) << r.output;
  r = tendril("run '" + scene + "' --out '" + out.string() + "'" + settings + " --set integrator.resume_from='" +
              (out / "checkpoint.txt").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  r = tendril("run '" + scene + "' --out '" + (dir_ / "whole").string() + "'" + settings);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string resumed = read(out / "order_parameters.csv"), whole = read(dir_ / "whole" / "order_parameters.csv");
  ASSERT_GT(steps_of(whole).size(), 30u);
  EXPECT_EQ(steps_of(resumed), steps_of(whole));
  EXPECT_EQ(resumed, whole);
  EXPECT_EQ(read(out / "order_parameters.json"), read(dir_ / "whole" / "order_parameters.json"));
}

// A contact run stopped past the contacts' onset and resumed into its folder writes every file
// the uninterrupted run writes, to the bit: the trajectory (the candidate pairs in one order,
// however the search's trees were built; the dashpot's masses of the step's beginning) and the
// resume step's own row, which the uninterrupted run reported with the lags frozen at that
// step's beginning (saved with the histories). Full Newton: a kept factorization is not in a
// checkpoint (docs/dynamics.md).
void expect_resumed_run_is_the_whole(const fs::path& dir, const std::string& scene, const std::string& settings, int stop,
                                     const std::function<void(const std::string& quantities)>& at_stop) {
  const fs::path out = dir / "cut", whole = dir / "whole";
  Result r = tendril("run '" + scene + "' --out '" + out.string() + "'" + settings + " --set integrator.max_steps=" + std::to_string(stop));
  ASSERT_EQ(r.status, 4) << r.output;
  at_stop(read(out / "quantities.csv"));
  r = tendril("run '" + scene + "' --out '" + out.string() + "'" + settings + " --set integrator.resume_from='" +
              (out / "checkpoint.txt").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  r = tendril("run '" + scene + "' --out '" + whole.string() + "'" + settings);
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_GT(steps_of(read(whole / "energy.csv")).size(), std::size_t(stop + 50));
  for (const char* f : {"energy.csv", "quantities.csv", "order_parameters.csv", "order_parameters.json"})
    EXPECT_EQ(read(out / f), read(whole / f)) << f;
}

// The value of a quantities.csv column in the row of a step.
double quantity_at(const std::string& csv, const std::string& column, int step) {
  std::istringstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, cell, ',');) names.push_back(cell);
  const auto col = std::find(names.begin(), names.end(), column);
  if (col == names.end()) return NAN;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::istringstream c(line); std::getline(c, cell, ',');) cells.push_back(cell);
    if (!cells.empty() && std::stoi(cells[0]) == step) return std::stod(cells[std::size_t(col - names.begin())]);
  }
  return NAN;
}

// The growing ring just past its first self-contact (l* ~ 2.08): capsule pairs blending their
// point and line laws, and the wall. order_parameters every 10th step: the resumed run first
// writes at 290, after the kept rows before 285.
TEST_F(Robust, ARingResumedPastItsFirstSelfContactContinuesToTheBit) {
  expect_resumed_run_is_the_whole(dir_, TENDRIL_SOURCE_DIR "/scenes/paper/ring_in_rigid_sphere_contact.yaml",
                                  " --quiet --set resolution=128 --set l_end=2.5 --set integrator.newton=full", 285,
                                  [](const std::string& q) {
                                    EXPECT_GT(quantity_at(q, "hertz_coulomb.contacts_filament_filament", 285), 0);
                                  });
}

// A ring growing in a sheet with friction (stick and slip) and restitution damping, whose
// dashpot's m* follows the growing mass.
TEST_F(Robust, ARingInASheetResumedWithFrictionContinuesToTheBit) {
  expect_resumed_run_is_the_whole(dir_, TENDRIL_SOURCE_DIR "/scenes/paper/ring_in_sheet.yaml",
                                  " --quiet --set level=2 --set resolution=48 --set l_end=1.6 --set mu=0.5"
                                  " --set integrator.newton=full --set observers.2.every=1000",
                                  200, [](const std::string& q) {
                                    EXPECT_GT(quantity_at(q, "hertz_coulomb.slip", 200), 0);
                                    EXPECT_GT(quantity_at(q, "hertz_coulomb.stick", 200), 0);
                                  });
}

// A checkpoint whose contact history was edited into nonsense (a count of 1e30 committed
// contacts) is refused with the checkpoint's path and the plugin's reason, not read past its end.
TEST_F(Robust, AnEditedContactHistoryInACheckpointIsRefusedWithItsPath) {
  const std::string scene = TENDRIL_SOURCE_DIR "/scenes/paper/ring_in_rigid_sphere_contact.yaml";
  const std::string settings = " --quiet --set resolution=128 --set l_end=2.5 --set integrator.newton=full";
  const fs::path out = dir_ / "cut";
  Result r = tendril("run '" + scene + "' --out '" + out.string() + "'" + settings + " --set integrator.max_steps=285");
  ASSERT_EQ(r.status, 4) << r.output;
  // The histories follow the contributions' order (the body, rigid_cavity, hertz_coulomb): the
  // last is hertz_coulomb's, "history <count> <dissipated friction> <dissipated damping> <contacts> ...".
  std::istringstream in(read(out / "checkpoint.txt"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  int last = -1;
  for (int i = 0; i < int(lines.size()); ++i)
    if (lines[i].rfind("history ", 0) == 0) last = i;
  ASSERT_GE(last, 0);
  std::istringstream fields(lines[last]);
  std::string key, count, a, b, contacts, rest;
  ASSERT_TRUE(fields >> key >> count >> a >> b >> contacts);
  ASSERT_GT(std::stod(contacts), 0);  // it holds committed contacts
  std::getline(fields, rest);
  lines[last] = key + " " + count + " " + a + " " + b + " 1e30" + rest;
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  const fs::path bad = dir_ / "edited_checkpoint.txt";
  std::ofstream(bad) << text;
  r = tendril("run '" + scene + "' --out '" + (dir_ / "resumed").string() + "'" + settings +
              " --set integrator.resume_from='" + bad.string() + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "resume_from " + bad.string() + ": hertz_coulomb: the checkpoint's contact history is cut "
                                 "short or malformed (a count of 1e+30 at entry 2)")) << r.output;
}

// --- leftovers of killed runs, write errors that say why ---
TEST_F(Robust, StaleTemporariesGoAndWriteErrorsNameTheFileAndTheReason) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "vtk");
  // pid 2147483646 does not exist (above any pid_max): a killed run's leftovers.
  std::ofstream(out / "energy.csv.tmp.2147483646") << "half";
  std::ofstream(out / "vtk" / "bar_000003.vtu.tmp.2147483646") << "half";
  std::ofstream(out / "notes.tmp.txt") << "mine";
  Result r = tendril("run '" + write("dyn.yaml", kDynamic) + "' --quiet --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "energy.csv.tmp.2147483646"));
  EXPECT_FALSE(fs::exists(out / "vtk" / "bar_000003.vtu.tmp.2147483646"));
  EXPECT_TRUE(fs::exists(out / "notes.tmp.txt"));
  // A folder where the CSV file should go: the rename fails, and the message says which file and why.
  fs::remove(out / "probe.csv");
  fs::create_directories(out / "probe.csv" / "x");
  r = tendril("run '" + (dir_ / "dyn.yaml").string() + "' --quiet --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot write '" + (out / "probe.csv").string() + "'")) << r.output;
  EXPECT_TRUE(contains(r.output, "Is a directory") || contains(r.output, "Directory not empty")) << r.output;
}

// --- --quiet off a terminal: no progress lines ---
TEST_F(Robust, QuietPrintsNoStepLines) {
  const Result r = tendril("run '" + write("dyn.yaml", kDynamic) + "' --quiet --out '" + (dir_ / "q").string() + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(contains(r.output, " step ")) << r.output;
  const Result loud = tendril("run '" + (dir_ / "dyn.yaml").string() + "' --out '" + (dir_ / "l").string() + "'");
  EXPECT_TRUE(contains(loud.output, " step ")) << loud.output;  // the plain progress lines the quiet run left out
}

// --- --set key=null removes an optional key ---
TEST_F(Robust, SetNullRemovesAKey) {
  const std::string scene = write("dyn.yaml", kDynamic);
  // Without dt newmark has nothing to start from: removing it must be noticed...
  Result r = tendril("check '" + scene + "' --set integrator.dt=null");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "dt")) << r.output;
  // ... and removing an optional key with a default restores the default.
  r = tendril("check '" + scene + "' --set integrator.adaptive=null");
  EXPECT_EQ(r.status, 0) << r.output;
}

// --- binaries: no empty RUNPATH entry (read as the current directory by the loader) ---
TEST_F(Robust, BinariesHaveNoEmptyRunpathEntries) {
  for (const std::string f : {std::string(TENDRIL_EXE), std::string(TENDRIL_CORE_LIB),
                              std::string(TENDRIL_PLUGIN_DIR) + "/libtendril_truss.so"}) {
    FILE* p = popen(("readelf -d '" + f + "' 2>&1").c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string out;
    char buf[4096];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    pclose(p);
    std::smatch m;
    if (!std::regex_search(out, m, std::regex("R(UN)?PATH\\).*\\[(.*)\\]"))) continue;  // none at all is fine
    const std::string rp = ":" + m[2].str() + ":";
    EXPECT_FALSE(contains(rp, "::")) << f << ": [" << m[2] << "]";
  }
}

// --- plugin folders other users can write to are refused ---
TEST_F(Robust, PluginFoldersWritableByOthersAreRefused) {
  const fs::path open_dir = dir_ / "open";
  fs::create_directories(open_dir);
  ::chmod(open_dir.c_str(), 0777);
  const Result r = tendril("plugins", "TENDRIL_PLUGIN_PATH='" + open_dir.string() + "'");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "writable by other users")) << r.output;
  ::chmod(open_dir.c_str(), 0755);
  EXPECT_EQ(tendril("plugins", "TENDRIL_PLUGIN_PATH='" + open_dir.string() + "'").status, 0);
}

// Strong friction (mu = 1) against the wall and between the ring's parts, with the static
// limit above the sliding one (mu_d = 0.9 mu_s): a contact that slips in one Newton iteration
// slides on for the rest of the step (contact/law README, "a slip latches"). Without the latch
// the iterations cycle between stick and slip at the static limit's jump, and the steps shrink
// until they pass it. The buckled ring with friction is chaotic: a change at the round-off level
// (Newton's stopping rule, the BLAS threads) moves one realization's step count by a factor of
// up to 6 either way, so the comparison is over eight seeds (64 elements to l = 3, the default
// settings): 15,098 against 28,728 steps, 1593 against 3867 rejected, 106,923 against 205,897
// Newton iterations. (With `indefinite: ldlt`, where the latch was first measured on seed 1
// alone as 981 against 4379 steps, the eight seeds give 13,184 against 17,287.)
TEST_F(Robust, StrongFrictionDoesNotCycleNewtonAtTheStaticLimit) {
  const std::string scene = TENDRIL_SOURCE_DIR "/scenes/paper/ring_in_rigid_sphere_contact.yaml";
  const std::string settings = " --quiet --set resolution=64 --set l_end=3 --set mu=1";
  const std::string unlatched = " --set interactions.0.friction.latch_slip=false --set interactions.1.friction.latch_slip=false";
  auto count = [](const std::string& json, const std::string& key) {
    std::smatch m;
    return std::regex_search(json, m, std::regex("\"" + key + "\": ([0-9.eE+-]+)")) ? std::stod(m[1]) : -1.0;
  };
  struct Totals {
    double steps = 0, rejected = 0, newton = 0;
    std::vector<double> disorder;
    std::string summaries;
  };
  auto run = [&](const std::string& name, const std::string& extra, Totals& t) {
    const fs::path out = dir_ / name;
    const Result r = tendril("run '" + scene + "' --out '" + out.string() + "'" + settings + extra);
    EXPECT_EQ(r.status, 0) << r.output;
    const std::string json = read(out / "summary.json");
    EXPECT_GT(count(json, "steps"), 0) << json;
    t.steps += count(json, "steps"), t.rejected += count(json, "rejected_steps"), t.newton += count(json, "newton_iterations");
    t.disorder.push_back(count(json, "turning_disorder"));
    t.summaries += json;
  };
  Totals latched, cycling;
  for (int seed = 1; seed <= 8; ++seed) {
    const std::string s = " --set seed=" + std::to_string(seed);
    run("latched" + std::to_string(seed), s, latched);
    run("cycling" + std::to_string(seed), s + unlatched, cycling);
  }
  const std::string both = latched.summaries + cycling.summaries;
  EXPECT_LT(latched.steps, 0.7 * cycling.steps) << both;
  EXPECT_LT(latched.rejected, 0.7 * cycling.rejected) << both;
  EXPECT_LT(latched.newton, 0.7 * cycling.newton) << both;
  // The latched runs grew to l = 3 (exit 0) with the ring trapped disordered, the classical side
  // of Fig. 4a: D of 0.44 to 0.97, all above 0.2.
  for (double D : latched.disorder) EXPECT_GT(D, 0.2) << both;
}

}  // namespace

namespace {

TEST_F(Robust, SlowGrowthStillBucklesOutOfPlane) {
  // The ring in the rigid frictionless sphere grown ten times slower than the template's
  // lambda = 1/s. Its seed deflection is damped away before the ring buckles, and the steps grow
  // to 1e-2 s while nothing moves. With LDL^T carrying on through the indefinite effective
  // tangent, generalized-alpha then damped the unstable mode out at every step: the ring stayed a
  // planar circle compressed by a third (length l 1.009 at growth 1.5, U_b R_f/EI 2.09, axial
  // energy 350 times the bending energy) and the run ended with exit 0. Rejected, the steps
  // shrink until they follow the instability and the ring takes the saddle.
  const std::string scene = TENDRIL_SOURCE_DIR "/scenes/paper/ring_in_rigid_sphere_contact.yaml";
  const fs::path out = dir_ / "slow";
  Result r = tendril("run '" + scene + "' --out '" + out.string() +
                     "' --quiet --set resolution=64 --set mu=0 --set lambda=0.1 --set l_end=1.5");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string json = read(out / "summary.json");
  auto value = [&](const std::string& key) {
    std::smatch m;
    return std::regex_search(json, m, std::regex("\"" + key + "\": ([0-9.eE+-]+)")) ? std::stod(m[1]) : -1.0;
  };
  // The filament has its length (l is measured along it, not the growth law's).
  EXPECT_GT(value("l"), 1.49) << json;
  // U_b R_f / EI on the e-cone rim, eq. 1 of the paper, at l = 1.5: 8.447 (Mueller, Ben Amar &
  // Guven 2008; `tendril reference --l 1.5:1.5`). The 64-element ring is within 1 %.
  EXPECT_NEAR(value("bending"), 8.447, 0.085) << json;
}

}  // namespace
