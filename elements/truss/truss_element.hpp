#pragma once
// The truss body: every cell of the mesh is one St. Venant–Kirchhoff bar (bar.hpp).
// This file and truss_element.cpp are the worked example of docs/writing-an-element.md.
#include <memory>
#include <vector>

#include <tendril/element.hpp>
#include <tendril/time_function.hpp>

namespace tendril::truss {

// Material and section of a truss body, already checked (truss_plugin.cpp reads them from the
// scene). Tests build one directly.
struct TrussProperties {
  double youngs_modulus = 0.0;  // E_mod, Pa
  double area = 0.0;            // A, m²
  double density = 0.0;         // kg/m³ (0: no mass)
  TimeFunctionPtr growth;       // reference length scale l(t); null means 1
};

class TrussElement final : public Element {
 public:
  TrussElement(const ElementArgs& args, TrussProperties props);

  int dofs_per_node() const override { return 3; }
  const CouplingList& couplings() const override { return couplings_; }
  std::vector<std::string> energy_parts() const override { return {"axial"}; }
  void evaluate(const StateView& state, LocalSink& sink) override;

  bool has_mass() const override { return props_.density > 0.0; }
  void mass(const StateView& state, LocalSink& sink) override;

  OutputGeometry output(const StateView& state) const override;
  ContactSurface contact_surface() const override;
  ContactMaterial contact_material() const override { return {props_.youngs_modulus, ContactMaterial{}.nu}; }

  // l(t)², the square of the growth factor: bar c's stress-free length² at time t is
  // l(t)² · mesh_length2_[c]. Throws Error if l(t) <= 0.
  double growth_squared(double t) const;

 private:
  TrussProperties props_;
  CouplingList couplings_;            // one group {a, b} (global nodes) per bar
  std::vector<double> mesh_length2_;  // squared bar lengths in the mesh, per cell
};

}  // namespace tendril::truss
