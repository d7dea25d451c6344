// Coulomb friction on a curved rigid wall against the capstan equation (Euler-Eytelwein): an
// arc of angle theta compressed along a spherical cavity's wall by P0 at one end and P1 at the
// other presses on it with N / R_f per unit length, so friction holds it while
// P0 / P1 <= exp(mu theta) and it slides beyond (scenes/capstan_in_sphere.yaml, mu = 0.5,
// theta = pi/2: exp(mu theta) = 2.193). Run through the CLI at 5 % either side of the limit.
#include <fstream>
#include <sstream>
#include <vector>

#include "cli_fixture.hpp"

namespace {

class Capstan : public Cli {
 protected:
  // Node 0's displacement along the arc (uy: the arc leaves node 0 along +y) at every step.
  std::vector<double> pushed_end_travel(double ratio) {
    const fs::path out = dir_ / ("ratio" + std::to_string(ratio));
    const Result r = tendril("run '" TENDRIL_SOURCE_DIR "/scenes/capstan_in_sphere.yaml' --quiet --out '" + out.string() +
                             "' --set ratio=" + std::to_string(ratio));
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream csv(out / "probe.csv");
    std::string line;
    std::getline(csv, line);
    int column = -1, k = 0;
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ','); ++k)
      if (name == "node0.uy") column = k;
    EXPECT_GE(column, 0) << line;
    std::vector<double> uy;
    if (column < 0) return uy;  // no such column: the callers' size checks fail with it
    while (std::getline(csv, line)) {
      std::stringstream row(line);
      std::string cell;
      int c = 0;
      while (c <= column && std::getline(row, cell, ',')) ++c;
      if (c <= column || cell.empty()) {
        ADD_FAILURE() << "probe.csv row without node0.uy: " << line;
        break;
      }
      uy.push_back(std::stod(cell));
    }
    return uy;
  }
};

TEST_F(Capstan, FrictionHoldsTheArcBelowExpMuThetaAndLetsItSlideAbove) {
  // Held: after the loads' ramp (half the run) the end stops where partial slip near the pushed
  // end left it (13 um). With the same loads and mu = 0.45 it travels 154 um.
  const std::vector<double> held = pushed_end_travel(0.95);
  ASSERT_GT(held.size(), 8u);
  const double held_end = held.back(), held_late = held[3 * held.size() / 4];
  EXPECT_LT(held_end, 3.0e-5);
  EXPECT_LT(std::abs(held_end - held_late), 0.01 * held_end);
  // Slides: by the end the arc has travelled ten times as far and is still going (276 um).
  // With the same loads and mu = 0.55 it stops at 28 um.
  const std::vector<double> slides = pushed_end_travel(1.05);
  ASSERT_GT(slides.size(), 8u);
  const double slid_end = slides.back(), slid_late = slides[3 * slides.size() / 4];
  EXPECT_GT(slid_end, 10 * held_end);
  EXPECT_GT(slid_end - slid_late, 0.1 * slid_end);
}

}  // namespace
