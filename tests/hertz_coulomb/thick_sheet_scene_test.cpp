// A closed sheet thicker than its mesh is fine (R/h = 5 on a level-3 icosphere: edges of
// 1.3 mm against h = 2 mm) at rest, stress free, with sheet-sheet contact searched. In the
// reference configuration a sheet touches itself nowhere, so there must be no sheet-sheet
// contact, no contact energy and a self-contact fraction of exactly 0. Before the reference
// exclusion (self_exclusion.distance), triangles two rings apart overlapped by h minus their
// distance and the sphere reported 15,180 contacts and the whole area in contact.
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include <tendril_test/recording_run.hpp>

namespace {

TEST(ThickSheetScene, AClosedSheetAtRestDoesNotTouchItself) {
  tendril::Registry registry;
  tendril::PluginLoader loader{registry};
  const std::string yaml = R"(
bodies:
  - name: sheet
    element: loop_shell
    mesh: {generator: icosphere, radius: 0.01, level: 3}
    material: {E: 1.0e5, nu: 0.3, density: 1000}
    thickness: 0.002
    pressure: 1.0e-3
    boundary:
      - {nodes: [0], fix: [ux, uy, uz]}
      - {nodes: [1], fix: [ux, uy]}
      - {nodes: [2], fix: [uz]}
interactions:
  - {type: hertz_coulomb, bodies: [sheet], pairs: [sheet-sheet]}
integrator: {type: static, steps: 2, t_end: 1}
)";
  auto s = tendril::load_scene_text(yaml, "thick.yaml", tendril::SceneOptions{}, loader);
  tendril::testing::RecordingRun run(s->model, [](const tendril::Model&, const tendril::StepInfo&) {});
  s->integrator->run(run);
  const auto& contact = *s->model.interactions()[0].model;
  EXPECT_TRUE(contact.contacts(s->model.view()).empty());
  std::map<std::string, double> q;
  for (const auto& [name, v] : contact.quantities(s->model.view())) q[name] = v;
  EXPECT_EQ(q.at("contacts_sheet_sheet"), 0.0);
  EXPECT_EQ(q.at("contact_energy"), 0.0);
  EXPECT_EQ(q.at("self_contact_fraction.sheet"), 0.0);
  EXPECT_GE(q.at("searches_sheet_sheet"), 1.0);  // it was searched
}

}  // namespace
