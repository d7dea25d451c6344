#pragma once
// The Reissner beam body: every cell of a centreline mesh is one co-rotational two-node
// Timoshenko beam (corotational.hpp, local_timoshenko.hpp); 6 DOFs per node.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <tendril/element.hpp>
#include <tendril/time_function.hpp>

#include "corotational.hpp"

namespace tendril::beam {

// Which shape is stress-free. Mesh: the meshed centreline with its reference triads (a ring
// mesh is a naturally curved ring). Straight: a naturally straight rod with untwisted triads
// (optionally with a natural curvature), bent into the meshed shape at t = 0 -- the paper's
// filament.
enum class Reference { Mesh, Straight };

// Checked properties of a beam body (reissner_beam_plugin.cpp reads them from the scene;
// tests build them directly).
struct BeamProperties {
  SectionStiffness stiffness;
  double contact_radius = 0;    // radius of the contact segments; 0: none
  ContactMaterial contact_material;  // E and nu of the section's material (unknown for a general section)
  double mass_per_length = 0;   // rho A
  double rotary_inertia[3] = {0, 0, 0};  // rho J, rho I1, rho I2 per length (about d1, d2, d3)
  bool consistent_mass = false; // consistent translational mass (rotational is always lumped)
  TimeFunctionPtr growth;       // reference length scale l(t); null means 1
  Reference reference = Reference::Mesh;
  // Straight reference only: natural curvature kappa0(t) (1/m) about d3, bending d1 towards
  // d2 (towards the centre of a ring meshed by the kernel's generator); null means 0.
  TimeFunctionPtr natural_curvature;
  // Growth zone (both unset: every element grows). Node range [first, last] (inclusive,
  // body-local) or reference arclength interval [s0, s1] of the element midpoints.
  std::optional<std::pair<int, int>> growth_nodes;
  std::optional<std::pair<double, double>> growth_arclength;
  std::optional<Vec3> normal;   // initial normal for the reference triads
  // Bodies with at least this many elements are evaluated by several threads (OpenMP),
  // colour by colour so that no two concurrent elements share a node. Off by default: on a
  // loaded machine the barriers between colours cost more than they save.
  int parallel_threshold = std::numeric_limits<int>::max();
};

class ReissnerBeamElement final : public Element {
 public:
  ReissnerBeamElement(const ElementArgs& args, BeamProperties props);

  int dofs_per_node() const override { return 6; }
  const CouplingList& couplings() const override { return couplings_; }
  std::vector<std::string> energy_parts() const override { return {"bending", "torsion", "axial", "shear"}; }
  void evaluate(const StateView& state, LocalSink& sink) override;
  void reference_orientations(double* Q) const override;

  bool has_mass() const override { return props_.mass_per_length > 0; }
  void mass(const StateView& state, LocalSink& sink) override;

  OutputGeometry output(const StateView& state) const override;
  ContactSurface contact_surface() const override;
  ContactMaterial contact_material() const override { return props_.contact_material; }

  // Stress-free length of element `cell` at time t.
  double reference_length(int cell, double t) const;
  const BeamProperties& properties() const { return props_; }
  // Evaluates one element at the state (for output and tests).
  void evaluate_cell(const StateView& state, int cell, bool gradient, bool tangent, CorotationalResult& r) const;

 private:
  BeamProperties props_;
  std::string body_name_;
  CouplingList couplings_;
  std::vector<Mat3> triads_;        // reference triads per body node
  std::vector<double> mesh_length_; // per cell
  std::vector<Mat3> offset1_, offset2_;  // C_i = Q_i^T E0 per cell
  std::vector<bool> grows_;         // per cell
  std::vector<std::vector<int>> colours_;  // cells grouped so that no two in a group share a node
};

}  // namespace tendril::beam
