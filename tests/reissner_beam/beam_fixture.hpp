#pragma once
// A beam body in a kernel Model with a plain Newton loop on the kernel's System (sparse
// assembly, CHOLMOD), for tests that need equilibria without an integrator plugin.
#include <memory>
#include <vector>

#include <tendril/model.hpp>
#include <tendril/system.hpp>

#include "reissner_beam_element.hpp"

namespace tendril::beam::testing {

Mesh straight_mesh(const Vec3& a, const Vec3& b, int elements);
Mesh circle_mesh(double radius, int elements);  // closed, in the xy plane, counter-clockwise

// DOF-local indices: 0..2 translations, 3..5 rotations.
class BeamFixture {
 public:
  BeamFixture(const Mesh& mesh, BeamProperties props);
  void fix(int node, std::vector<int> local);
  void fix_all(int node) { fix(node, {0, 1, 2, 3, 4, 5}); }
  // Dead load value * t at (node, local DOF).
  void load(int node, int local, double value);
  void finalize();
  // Newton at pseudo-time t from the current state until |residual|_inf <= tol.
  // Returns the iterations; throws if it does not converge within max_iterations.
  int solve(double t, double tol, int max_iterations = 40);

  Vec3 position(int node) const;
  Mat3 triad(int node) const;
  double energy() { system->evaluate(false); return system->energy(); }

  Model model;
  Timers timers;
  std::unique_ptr<System> system;
  ReissnerBeamElement* beam = nullptr;
  std::vector<double> residual_history;  // |r|_inf of every iteration of the last solve
};

}  // namespace tendril::beam::testing
