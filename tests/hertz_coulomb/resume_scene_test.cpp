// A dynamic run with sliding, sticking frictional contact resumed from a checkpoint continues to
// the bit: the contacts' stick springs and the dissipated energy are in the checkpoint.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <tendril_test/recording_run.hpp>

namespace {

struct Scene {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  std::unique_ptr<tendril::LoadedScene> scene;
  explicit Scene(const std::string& yaml) {
    scene = tendril::load_scene_text(yaml, "test.yaml", tendril::SceneOptions{}, loader);
  }
  std::unique_ptr<tendril::testing::RecordingRun> run(const std::string& dir, int stop_after = -1) {
    auto r = std::make_unique<tendril::testing::RecordingRun>(scene->model, dir, nullptr);
    r->stop_after = stop_after;
    scene->integrator->run(*r);
    return r;
  }
};

std::string dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("tendril_hertz_coulomb_" + name)).string();
}

// The upper beam is pressed onto the lower one and dragged back and forth along it (its ux
// goes forth, holds, goes back and forth again), so the contact slips and sticks in turn.
std::string scene(const std::string& extra) {
  return R"(
bodies:
  - name: lower
    element: reissner_beam
    mesh: {generator: line, start: [-0.5, 0, 0], end: [0.5, 0, 0], elements: 3}
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.05}
    boundary:
      - {nodes: [0, 3], fix: all}
  - name: upper
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.1, -0.5, 0.0998], [-0.1, 0.5, 0.0998]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3, rho: 1000}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: [uy, rx, ry, rz]}
      - {all: true, prescribe: {dof: ux, value: {type: table, points: [[0, 0], [0.01, 0.004], [0.02, 0.004], [0.03, -0.002], [0.04, 0.003]]}}}
    loads:
      - {all: true, force: [0, 0, -5.0], scale: 1.0}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}, friction: {mu_s: 0.5}, damping: {restitution: 0.5}}
integrator: {type: newmark, dt: 1.0e-3, adaptive: false, max_steps: 40, t_end: 10)" + extra + "}\n";
}

double quantity(const tendril::LoadedScene& s, const std::string& name) {
  for (const auto& [n, v] : s.model.interactions()[0].model->quantities(s.model.view()))
    if (n == name) return v;
  return NAN;
}

TEST(HertzCoulombScene, ResumedFrictionalRunContinuesToTheBit) {
  Scene a(scene(""));
  a.run(dir("resume_whole"));
  Scene b(scene(""));
  b.run(dir("resume_first"), 17);
  const std::string cp = dir("resume_first") + "/checkpoint.txt";
  ASSERT_TRUE(std::filesystem::exists(cp));
  Scene c(scene(", resume_from: " + cp));
  c.run(dir("resume_second"));
  const auto& sa = a.scene->model.state();
  const auto& sc = c.scene->model.state();
  EXPECT_NEAR(sa.t, 0.04, 1e-12);  // 40 steps
  EXPECT_EQ(sa.t, sc.t);
  EXPECT_EQ(sa.x, sc.x);
  EXPECT_EQ(sa.v, sc.v);
  EXPECT_EQ(quantity(*a.scene, "dissipated_friction"), quantity(*c.scene, "dissipated_friction"));
  EXPECT_EQ(quantity(*a.scene, "dissipated_damping"), quantity(*c.scene, "dissipated_damping"));
  EXPECT_GT(quantity(*a.scene, "dissipated_friction"), 0.0);  // it did slide
  EXPECT_GT(quantity(*a.scene, "contacts_filament_filament"), 0.0);
}

}  // namespace

namespace {

// A checkpoint's contact history that was cut short or hand-edited into nonsense is an error
// that says so, not a read past its end.
void expect_refused(tendril::ContactModel& contact, std::vector<double> h) {
  try {
    contact.load_history(h);
    ADD_FAILURE() << "a malformed history of " << h.size() << " numbers was accepted";
  } catch (const tendril::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cut short or malformed"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(HertzCoulombScene, AMalformedCheckpointHistoryIsAnErrorNotACrash) {
  Scene a(scene(""));
  a.run(dir("malformed"), 17);
  tendril::ContactModel& contact = *a.scene->model.interactions()[0].model;
  const std::vector<double> h = contact.save_history();
  ASSERT_GT(h[2], 0.0);  // it holds committed contacts
  contact.load_history(h);  // as saved: fine
  EXPECT_EQ(contact.save_history(), h);
  for (double bad : {-1.0, 0.5, 1e30, double(NAN)}) {
    std::vector<double> edited = h;
    edited[2] = bad;
    expect_refused(contact, edited);
  }
  expect_refused(contact, std::vector<double>(h.begin(), h.begin() + 5));  // cut inside the contacts
  expect_refused(contact, {0.0, 0.0});                                     // no count at all
  // The last number is the last step's speed (the skin's size), optional as in checkpoints
  // written before it; one number short of it (the reported sections' orientations).
  EXPECT_GT(h.back(), 0.0);
  contact.load_history(std::vector<double>(h.begin(), h.end() - 1));
  expect_refused(contact, std::vector<double>(h.begin(), h.end() - 2));
  // A well-formed but short set of orientations (one node's of all) is not taken for all nodes:
  // the resumed run's first look at its state then reads no orientation past the set's end.
  const std::size_t q = 4 * std::size_t(a.scene->model.num_nodes()), at = h.size() - q - 2;
  ASSERT_EQ(h[at], double(q));
  std::vector<double> short_set(h.begin(), h.begin() + std::ptrdiff_t(at));
  short_set.push_back(4);
  short_set.insert(short_set.end(), h.begin() + std::ptrdiff_t(at + 1), h.begin() + std::ptrdiff_t(at + 5));
  short_set.push_back(h.back());
  contact.load_history(short_set);
  tendril::StepContext look;
  look.opens_step = false;
  contact.begin_step(a.scene->model.view(), look);
  EXPECT_GT(quantity(*a.scene, "contacts_filament_filament"), 0.0);
}
