// Short runs of the shipped scenes with a ring inside an elastic sheet or a polar field
// (scenes/ring_in_sheet.yaml, scenes/shrinking_sheet.yaml, scenes/paper/ring_in_sheet.yaml,
// scenes/paper/ring_in_polar_field.yaml), reduced by --set overrides to seconds, against
// numbers derived from the scenes' geometry:
// - a ring of fixed length (or before the sheet or field resists) has the bending energy of a
//   naturally straight rod closed into a circle, U_b = pi E I / R;
// - a free sheet whose reference is scaled by s encloses s^3 of its volume;
// - the ring first touches the sheet when the gap closes: its initial radius R_f is the sheet's
//   contact surface minus h/2, r, the clearance c and the sag of the flat contact triangles,
//   so first contact lies in a band set by the sag and by the seed ring's deflection;
// - every overlap is the Hertz overlap of its normal force, and stays a small part of r.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tendril/plugin_loader.hpp"
#include "tendril/scene.hpp"

namespace {

using Table = std::vector<std::map<std::string, double>>;

Table read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> head;
  Table rows;
  if (!std::getline(in, line)) return rows;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) head.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::map<std::string, double> row;
    for (size_t i = 0; std::getline(ss, cell, ',') && i < head.size(); ++i) row[head[i]] = std::stod(cell);
    rows.push_back(row);
  }
  return rows;
}

struct SceneRun {
  std::unique_ptr<tendril::LoadedScene> scene;
  std::string out;
  tendril::RunStats stats;
  double param(const std::string& name) const {
    for (const auto& p : scene->parameters.parameters)
      if (p.name == name) return p.value;
    ADD_FAILURE() << "no parameter " << name;
    return NAN;
  }
};

SceneRun run(tendril::PluginLoader& loader, const std::string& scene, const std::string& tag,
        std::vector<std::string> overrides) {
  SceneRun r;
  tendril::SceneOptions opt;
  opt.overrides = std::move(overrides);
  r.out = (std::filesystem::temp_directory_path() / ("tendril_sheet_scene_" + tag)).string();
  std::filesystem::remove_all(r.out);
  opt.output_dir = r.out;
  r.scene = tendril::load_scene(std::string(TENDRIL_SOURCE_DIR) + "/scenes/" + scene, opt, loader);
  r.stats = tendril::run_scene(*r.scene, loader, false);
  return r;
}

const tendril::ContactModel* contact_model(const tendril::LoadedScene& s) {
  for (const auto& i : s.model.interactions())
    if (auto* c = dynamic_cast<const tendril::ContactModel*>(i.model.get())) return c;
  return nullptr;
}

// Every active filament–sheet pair is a line contact (contact/hertz_coulomb/capsule_line.hpp):
// Hertz spheres of radius r along the capsule, weights w_q summing to L_e / r, each end sample's
// w = (L_e / r) / (2 pieces). Its normal force, the sum of w_q k delta_q^(3/2) over the touching
// samples, lies between the deepest sample's share at the end weight and the whole capsule at
// the deepest overlap (k = 4/3 E* sqrt(r)); and no overlap reaches a tenth of r. The weights come
// from the capsule's chord at the step's beginning, within 1 % of the grown arc length given.
void expect_hertz_overlaps(const tendril::LoadedScene& s, double r, double E_f, double E_s, double nu,
                           double element_length) {
  const auto* contact = contact_model(s);
  ASSERT_NE(contact, nullptr);
  const double Estar = 1.0 / ((1 - nu * nu) / E_f + (1 - nu * nu) / E_s);
  const double k = 4.0 / 3.0 * Estar * std::sqrt(r);
  const double beads = element_length / r;
  const int pieces = std::clamp(int(std::ceil(beads)), 2, 15);
  const auto records = contact->contacts(s.model.view());
  ASSERT_FALSE(records.empty());
  double deepest = 0;
  for (const auto& c : records) {
    deepest = std::max(deepest, -c.gap);
    if (c.gap < 0 && c.normal_force > 0) {
      const double point = k * std::pow(-c.gap, 1.5);
      EXPECT_GE(c.normal_force, 0.99 * beads / (2 * pieces) * point);
      EXPECT_LE(c.normal_force, 1.01 * beads * point);
    }
  }
  EXPECT_LT(deepest, 0.1 * r);
}

TEST(SheetScenes, RingInSheetTouchesTheSheetWhereTheGapClosesAndStretchesIt) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  // Level-3 sheet, 64 elements, growth to l = 1.007 (first contact by l = 1.0070).
  SceneRun r = run(loader, "ring_in_sheet.yaml", "ring",
              {"level=3", "elements=64", "l_end=1.007", "steps=5"});
  ASSERT_EQ(r.stats.stop_reason, "t_end reached");
  const double R = r.param("R"), h = r.param("h"), rr = r.param("r"), R_f = r.param("R_f");
  const double sag = r.param("sag"), deflection = 0.02 * rr;
  const Table q = read_csv(r.out + "/quantities.csv");
  ASSERT_GE(q.size(), 4u);
  EXPECT_EQ(q.front().at("hertz_coulomb.contacts_filament_sheet"), 0.0);
  // First contact: R_f l + r reaches the contact surface less h/2. That surface lies between
  // R (the limit surface) and R - sag_max, the sag of the largest flat triangle; the scene's
  // sag is that of the mean edge, so the gap at l = 1 lies in (0, c + sag + deflection]: no
  // contact at the start (asserted above), and contact by l = 1 + (c + sag + deflection)/R_f.
  const double l_hi = (R - h / 2 - rr + deflection) / R_f;
  double l_before = 1, l_first = 0;
  for (const auto& row : q) {
    const double l = std::exp(row.at("time"));
    if (row.at("hertz_coulomb.contacts_filament_sheet") == 0) l_before = l;
    else if (l_first == 0) l_first = l;
  }
  ASSERT_GT(l_first, 1.0) << "the ring never touched the sheet";
  EXPECT_LE(l_before, l_hi);
  // The ring, too stiff in stretching to be shortened by the soft sheet, pushes it out: the
  // enclosed volume grows once contact is made.
  EXPECT_GT(q.back().at("sheet.enclosed_volume"), q.front().at("sheet.enclosed_volume") * (1 + 1e-4));
  // Before contact the ring is a circle of radius R_f l of a naturally straight rod.
  const Table e = read_csv(r.out + "/energy.csv");
  const double EI = r.param("E_f") * M_PI * std::pow(rr, 4) / 4;
  EXPECT_NEAR(e.front().at("filament.bending"), M_PI * EI / R_f, 1e-3 * M_PI * EI / R_f);
  expect_hertz_overlaps(*r.scene, rr, r.param("E_f"), r.param("E_s"), r.param("nu"),
                        2 * M_PI * R_f * 1.007 / 64);
  std::filesystem::remove_all(r.out);
}

TEST(SheetScenes, ShrinkingSheetFollowsItsReferenceUntilItMeetsTheRing) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  SceneRun r = run(loader, "shrinking_sheet.yaml", "shrinking", {"elements=64", "s_end=0.993", "steps=6"});
  ASSERT_EQ(r.stats.stop_reason, "t_end reached");
  const double R = r.param("R"), rr = r.param("r"), sag = r.param("sag");
  const double c = 0.05 * rr, deflection = 0.02 * rr;
  const Table q = read_csv(r.out + "/quantities.csv");
  ASSERT_GE(q.size(), 4u);
  const double V0 = q.front().at("sheet.enclosed_volume");
  const double s_hi = 1 - (c - deflection) / R, s_lo = 1 - (c + sag + deflection) / R;
  double s_first = 0;
  for (const auto& row : q) {
    const double s = 1 - row.at("time"), V = row.at("sheet.enclosed_volume");
    if (row.at("hertz_coulomb.contacts_filament_sheet") == 0) {
      // Free: the sheet is its scaled reference, V = s^3 V0.
      EXPECT_NEAR(V / (V0 * s * s * s), 1.0, 1e-9) << "s = " << s;
      EXPECT_GE(s, s_lo) << "no contact although the gap has closed";
    } else if (s_first == 0) {
      s_first = s;
    }
  }
  ASSERT_GT(s_first, 0) << "the sheet never met the ring";
  EXPECT_LE(s_first, s_hi);
  // Held out by the ring, the sheet encloses more than its free shrink.
  const double s_end = 1 - q.back().at("time");
  EXPECT_GT(q.back().at("sheet.enclosed_volume"), V0 * s_end * s_end * s_end * (1 + 1e-4));
  // The ring's length is fixed: its bending energy stays pi E I / R_f until it buckles.
  const Table e = read_csv(r.out + "/energy.csv");
  const double EI = r.param("E_f") * M_PI * std::pow(rr, 4) / 4, Ub = M_PI * EI / r.param("R_f");
  EXPECT_NEAR(e.back().at("filament.bending"), Ub, 2e-3 * Ub);
  expect_hertz_overlaps(*r.scene, rr, r.param("E_f"), r.param("E_s"), r.param("nu"), 2 * M_PI * r.param("R_f") / 64);
  std::filesystem::remove_all(r.out);
}

TEST(SheetScenes, PaperSheetTemplateStartsAsAStraightRodClosedIntoARing) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  SceneRun r = run(loader, "paper/ring_in_sheet.yaml", "paper_sheet",
              {"level=2", "resolution=64", "mu=0.5", "integrator.max_steps=2"});
  EXPECT_EQ(r.stats.stop_reason, "max_steps reached");
  const Table e = read_csv(r.out + "/energy.csv");
  ASSERT_GE(e.size(), 2u);
  const double rr = r.param("r"), EI = r.param("E_f") * M_PI * std::pow(rr, 4) / 4, Ub = M_PI * EI / r.param("R_f");
  EXPECT_NEAR(e.front().at("filament.bending"), Ub, 1e-3 * Ub);
  EXPECT_LT(e.front().at("filament.torsion"), 1e-9 * Ub);
  // Derived values: h = R / sqrt(gamma), E_s = E_f / epsilon, mu_d = 0.9 mu.
  EXPECT_DOUBLE_EQ(r.param("h"), r.param("R") / 20);
  EXPECT_DOUBLE_EQ(r.param("E_s"), 1e5);
  std::filesystem::remove_all(r.out);
}

// The template's default dynamics (Newmark, adaptive steps) through the ring's first contact
// with the sheet, on a level-2 sheet with 64 elements: growth is slow, so the ring follows the
// quasi-static path -- a circle of radius R_f l of a naturally straight rod, U_b = pi E I /
// (R_f l), until the gap closes -- then pushes the sheet out. Before the step control weighted
// rotations by the nodes' radius of gyration, annihilated the unresolved modes (rho_infinity 0)
// and had the contact dashpot in the tangent, this run took 1,000s of steps of ~1e-5 s (see
// scenes/paper/README.md); the step bound below is far from the ~20 steps it takes now, and
// far below the earlier count.
TEST(SheetScenes, PaperSheetTemplateGrowsQuasiStaticallyThroughFirstContactInFewSteps) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  SceneRun r = run(loader, "paper/ring_in_sheet.yaml", "paper_sheet_contact", {"level=2", "resolution=64", "l_end=1.03"});
  ASSERT_EQ(r.stats.stop_reason, "t_end reached");
  EXPECT_LE(r.stats.steps, 100);
  const double R = r.param("R"), h = r.param("h"), rr = r.param("r"), R_f = r.param("R_f"), lambda = r.param("lambda");
  const double EI = r.param("E_f") * M_PI * std::pow(rr, 4) / 4;
  const Table q = read_csv(r.out + "/quantities.csv"), e = read_csv(r.out + "/energy.csv");
  ASSERT_EQ(q.size(), e.size());
  ASSERT_GE(q.size(), 5u);
  EXPECT_EQ(q.front().at("hertz_coulomb.contacts_filament_sheet"), 0.0);
  const double l_hi = (R - h / 2 - rr + 0.02 * rr) / R_f;  // the gap has closed (as in the static test)
  double l_before = 1, l_first = 0;
  int free_rows = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    ASSERT_DOUBLE_EQ(q[i].at("time"), e[i].at("time"));
    const double l = std::exp(lambda * q[i].at("time"));
    if (q[i].at("hertz_coulomb.contacts_filament_sheet") == 0) {
      l_before = l;
      if (l_first == 0) {
        // Free growth: inertia does not show, the ring is the grown circle, U_b(l) = U_b(1) / l
        // (U_b(1) = pi E I / R_f up to the polygon's discretization).
        const double Ub = e.front().at("filament.bending") / l;
        EXPECT_NEAR(e[i].at("filament.bending"), Ub, 1e-4 * Ub) << "l = " << l;
        ++free_rows;
      }
    } else if (l_first == 0) {
      l_first = l;
    }
  }
  EXPECT_GE(free_rows, 3);
  EXPECT_NEAR(e.front().at("filament.bending"), M_PI * EI / R_f, 1e-3 * M_PI * EI / R_f);
  ASSERT_GT(l_first, 1.0) << "the ring never touched the sheet";
  EXPECT_LE(l_before, l_hi);
  EXPECT_GT(q.back().at("sheet.enclosed_volume"), q.front().at("sheet.enclosed_volume") * (1 + 1e-3));
  // (The normal forces carry the Kelvin-Voigt dashpot here, so only the overlaps' size is checked.)
  const auto* contact = contact_model(*r.scene);
  ASSERT_NE(contact, nullptr);
  double deepest = 0;
  for (const auto& c : contact->contacts(r.scene->model.view())) deepest = std::max(deepest, -c.gap);
  EXPECT_GT(deepest, 0.0);
  EXPECT_LT(deepest, 0.1 * rr);
  std::filesystem::remove_all(r.out);
}

// Before it buckles, the ring in the field is a circle of radius rho = l R_f (1 - T/EA), the hoop
// compression T = k N p rho^(p-1) / (2 pi) shortening it: the field energy is N k rho^p and the
// bending energy pi E I / rho. (kappa = 1: T R^2 / EI = l^3 stays below the saddle's 4 up to
// l = 1.587; no seed load, so the circle is exact; the template's dynamics at lambda = 10 moves
// the radius by inertia and damping by less than 1e-5.)
TEST(SheetScenes, PolarFieldTemplateHoldsTheRingAtItsGrownRadius) {
  tendril::Registry reg;
  tendril::PluginLoader loader(reg);
  SceneRun r = run(loader, "paper/ring_in_polar_field.yaml", "polar", {"kappa=1", "seed_load=0", "l_end=1.2"});
  ASSERT_EQ(r.stats.stop_reason, "t_end reached");
  const Table e = read_csv(r.out + "/energy.csv");
  const double l = std::exp(r.param("lambda") * e.back().at("time"));
  ASSERT_NEAR(l, 1.2, 1e-9);
  const double rr = r.param("r"), E = r.param("E_f"), EI = E * M_PI * std::pow(rr, 4) / 4, EA = E * M_PI * rr * rr;
  const double N = 64, k = r.param("k"), p = r.param("p");
  double rho = l * r.param("R_f");
  for (int it = 0; it < 5; ++it) rho = l * r.param("R_f") * (1 - k * N * p * std::pow(rho, p - 1) / (2 * M_PI) / EA);
  const double field = N * k * std::pow(rho, p);
  EXPECT_NEAR(e.back().at("polar_field.field"), field, 2e-4 * field);
  EXPECT_NEAR(e.back().at("filament.bending"), M_PI * EI / rho, 2e-3 * M_PI * EI / rho);
  EXPECT_EQ(e.back().at("hertz_coulomb.contact"), 0.0);
  std::filesystem::remove_all(r.out);
}

}  // namespace
