#pragma once
// The loop_shell body: Kirchhoff-Love thin sheet on a Loop subdivision surface (Cirak,
// Ortiz & Schröder 2000), 3 displacement DOFs per control node. One coupling group per
// triangle: the triangle's one-ring (12 nodes on regular patches, valence + 6 next to an
// irregular vertex).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <tendril/element.hpp>

#include "growth.hpp"
#include "kirchhoff_love.hpp"
#include "limit_mask.hpp"
#include "parallel_split.hpp"
#include "subdivision_surface.hpp"

namespace tendril::loop_shell {

struct ShellProperties {
  double youngs_modulus = 0, poisson = 0.3, thickness = 0, density = 0;
  int quadrature = 3;
  bool consistent_mass = false;
  bool boundary_ghosts = true;       // extrapolated ghosts beyond open edges (boundary_ghosts.hpp)
  TimeFunctionPtr pressure;          // follower pressure p(t), potential -p V
  TimeFunctionPtr reference_scale;   // isotropic reference scale s(t)
  // Anisotropic in-plane growth (growth.hpp): g1(t) along the direction projected onto the
  // surface, g2(t) across it; off when growth_along is null.
  TimeFunctionPtr growth_along, growth_across;
  std::array<double, 3> growth_direction{1, 0, 0};
  std::array<double, 3> body_force{0, 0, 0};  // dead load per reference area (N/m^2)
  TimeFunctionPtr body_force_scale;
};

class LoopShellElement : public Element {
 public:
  LoopShellElement(const ElementArgs& args, ShellProperties props);

  int dofs_per_node() const override { return 3; }
  const CouplingList& couplings() const override { return couplings_; }
  // "pressure" is -p V, "body_force" is -\int b . x dA; both are potentials of the loads.
  std::vector<std::string> energy_parts() const override {
    return {"membrane", "bending", "pressure", "body_force"};
  }
  void evaluate(const StateView& state, LocalSink& sink) override;
  bool has_mass() const override { return props_.density > 0; }
  void mass(const StateView& state, LocalSink& sink) override;
  // A control node stands for its limit point: point loads act there.
  std::vector<NodeWeight> node_point(int node) const override;
  OutputGeometry output(const StateView& state) const override;
  ContactSurface contact_surface() const override;
  ContactMaterial contact_material() const override { return {props_.youngs_modulus, props_.poisson}; }

  // enclosed_volume (the V of the pressure potential) and area of the limit surface.
  std::vector<std::pair<std::string, double>> quantities(const StateView& state) const override;
  // Volume enclosed by the limit surface (meaningful for closed, outward-oriented surfaces).
  double enclosed_volume(const StateView& state) const;
  int num_irregular() const;

 private:
  struct ElementData {
    int shape = 0;        // index of the first quadrature point's table in tables_
    bool shared = false;  // uses the shared regular table
  };
  struct LoadState { double s = 1, g1 = 1, g2 = 1, p = 0; Vec3 b = Vec3::Zero(); bool body = false; };
  struct Energies { double membrane = 0, bending = 0, pressure = 0, body = 0; };
  LoadState loads_at(double t) const;
  template <int N>
  void element_block(const double* x, int e, const LoadState& L, bool grad, bool hess, double* f,
                     double* K, Energies& en) const;
  // Shape functions at one quadrature point: 6 rows (N, N_1, N_2, N_11, N_22, N_12) x n.
  const double* table(int e, int q) const;
  SurfacePoint surface_point(const double* x, int e, int q) const;
  // The stress-free state at a quadrature point: mesh geometry, grown, then scaled by s.
  ReferencePoint reference(int e, int q, const LoadState& L) const;

  ShellProperties props_;
  std::unique_ptr<SubdivisionSurface> surface_;
  CouplingList couplings_;
  std::vector<double> weights_;            // quadrature weights (sum 1/2)
  std::vector<double> shared_table_;       // regular patches: nq * 6 * 12
  std::vector<double> tables_;             // other patches
  std::vector<ElementData> data_;
  std::vector<ReferencePoint> reference_;  // per element and quadrature point, at s = 1
  std::vector<GrowthFrame> growth_frames_; // per element and quadrature point, if growth is on
  ParallelPhases split_;  // parallel assembly (parallel_split.hpp)
  int max_nodes_ = 0;
  std::vector<Weights> limit_masks_;  // per real node, over body-local real nodes
};

}  // namespace tendril::loop_shell
