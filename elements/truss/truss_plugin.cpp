// Registration of the "truss" element type: its parameter schema, its factory and the
// conformance samples on which the generic test suite checks it.
#include <memory>

#include <tendril/plugin.hpp>

#include "truss_element.hpp"

namespace tendril::truss {
namespace {

// Every key a truss body accepts besides the kernel's own (name, element, mesh, boundary,
// loads). The kernel validates scene input against this before anything is built.
Schema truss_schema() {
  Schema s;
  s.real("material.E", "Pa", "Young's modulus of the St. Venant-Kirchhoff bar material")
      .required()
      .positive();
  s.real("material.density", "kg/m^3", "mass density; 0 gives a massless truss (statics only)")
      .defaults(0.0)
      .non_negative();
  s.real("section.A", "m^2", "cross-section area of every bar").required().positive();
  s.time_function("growth", "-",
                  "reference length scale l(t): the stress-free length of a bar is l(t) times "
                  "its mesh length")
      .defaults(make_constant(1.0));
  return s;
}

std::unique_ptr<Element> make_truss(const ElementArgs& args) {
  TrussProperties props;
  props.youngs_modulus = args.params.real("material.E");
  props.density = args.params.real("material.density");
  props.area = args.params.real("section.A");
  props.growth = args.params.time_function("growth");
  return std::make_unique<TrussElement>(args, std::move(props));
}

void register_types(Registry& r) {
  r.add_element("truss",
                "geometrically nonlinear bar (St. Venant-Kirchhoff), 3 DOFs per node; "
                "energy part 'axial'",
                truss_schema(), make_truss);

  // A single bar, oblique in space, so no component of force or tangent is trivially zero.
  r.add_sample("truss", {"single_bar_3d", R"(
bodies:
  - name: bar
    element: truss
    mesh: {generator: explicit, nodes: [[0, 0, 0], [0.6, 0.3, -0.2]], cells: [[0, 1]]}
    material: {E: 2.0e9}
    section: {A: 1.0e-4}
)"});
  // A small spatial truss (a square pyramid with a diagonal: 5 nodes, 9 bars, nodes shared by
  // up to 5 bars), growing and with mass, so assembly over shared nodes, l(t) and mass() are
  // all exercised.
  r.add_sample("truss", {"pyramid_truss_3d", R"(
bodies:
  - name: pyramid
    element: truss
    mesh:
      generator: explicit
      nodes: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.4, 0.8]]
      cells: [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [0, 4], [1, 4], [2, 4], [3, 4]]
    material: {E: 7.0e10, density: 2700}
    section: {A: 2.0e-5}
    growth: {type: linear, value0: 1.0, slope: 0.05}
)"});
}

}  // namespace
}  // namespace tendril::truss

TENDRIL_PLUGIN("truss", tendril::truss::register_types)
