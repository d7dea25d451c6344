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

// Growth by injection (docs/reissner-beam.md): the whole growth l(t) of the reference length
// enters at one node, the site, through the elements at the site (both, or the one that
// starts there); when they exceed twice the element size they are split, a new element of
// the element size left behind on the far side.
struct Injection {
  int site = 0;               // body-local node
  double element_size = 0;    // h: the length of the inserted elements
  bool both_sides = true;     // feed both elements at the site (a ring fed into both arms)
};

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
  std::optional<Injection> injection;  // growth by injection (needs reference: straight)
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

  // Growth by injection: the injection element is split between steps.
  bool remeshes() const override { return props_.injection.has_value(); }
  std::vector<NewNode> remesh(const StateView& committed) override;
  bool follows_layout_changes() const override { return true; }  // its own insertions only
  // Cells (body-local node pairs) in the order along the centreline, and their number.
  const std::vector<int>& cells() const { return cells_; }
  int num_cells() const { return int(cells_.size()) / 2; }
  // The cells the growth enters through (1 or 2), each with the site at its end site_end[k].
  const std::vector<int>& injection_cells() const { return injection_cells_; }
  // Committed history: the inserted cells and their lengths (so a checkpoint restores the
  // current mesh). Empty while nothing has been inserted.
  std::vector<double> save_history() const override;
  void load_history(const std::vector<double>& h) override;

  // Stress-free length of element `cell` at time t.
  double reference_length(int cell, double t) const;
  const BeamProperties& properties() const { return props_; }
  // Evaluates one element at the state (for output and tests).
  void evaluate_cell(const StateView& state, int cell, bool gradient, bool tangent, CorotationalResult& r) const;

 private:
  void build_couplings();  // couplings_ and colours_ from cells_
  // Splits injection cell k, of length L, once at the state (nodes beyond the view's count are
  // in `added`), returning the new node.
  NewNode split_injection_cell(const StateView& s, int k, double L, const std::vector<NewNode>& added);
  bool is_injection_cell(int cell) const;

  BeamProperties props_;
  std::string body_name_;
  std::vector<int> cells_;          // 2 body-local nodes per cell, along the centreline
  int num_nodes_ = 0;               // body nodes (mesh nodes + inserted ones)
  int mesh_nodes_ = 0, mesh_cells_ = 0;
  std::vector<int> injection_cells_, site_end_;  // injection: cells at the site, the site's end (0, 1)
  double total_length0_ = 0;        // injection: the mesh's total length (grown by l(t))
  double fixed_length_ = 0;         // injection: the lengths of all cells but the injection ones
  CouplingList couplings_;
  std::vector<Mat3> triads_;        // reference triads per body node
  std::vector<double> mesh_length_; // per cell
  std::vector<Mat3> offset1_, offset2_;  // C_i = Q_i^T E0 per cell
  std::vector<bool> grows_;         // per cell
  std::vector<std::vector<int>> colours_;  // cells grouped so that no two in a group share a node
};

}  // namespace tendril::beam
