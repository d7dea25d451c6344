#include <tendril/plugin.hpp>

#include "rigid_cavity.hpp"

namespace {

void register_types(tendril::Registry& r) {
  tendril::Schema s;
  s.string("shape", "sphere (a cavity, bodies inside) or plane (infinite, or a finite plate with plane.size)").one_of({"sphere", "plane"}).defaults(std::string("sphere"));
  s.add("center", tendril::ParamType::RealList, "m", "centre of the cavity").size(3).defaults(std::vector<double>{0, 0, 0});
  s.real("radius", "m", "inner radius of the cavity wall (shape: sphere)").positive().optional();
  s.time_function("radius_scale", "-", "R(t) = radius * radius_scale(t): a shrinking (or widening) cavity").positive().defaults(tendril::make_constant(1.0));
  s.add("plane.point", tendril::ParamType::RealList, "m", "a point of the plane (the centre of a finite plate)").size(3).defaults(std::vector<double>{0, 0, 0});
  s.add("plane.normal", tendril::ParamType::RealList, "-", "the plane's normal, towards the side the bodies are on").size(3).defaults(std::vector<double>{0, 0, 1});
  s.add("plane.size", tendril::ParamType::RealList, "m", "side lengths [a, b] of a finite rectangular plate (default: an infinite plane, a half-space)").size(2).optional();
  s.add("plane.axis", tendril::ParamType::RealList, "-", "direction of the plate's first side (projected on the plane; default: any)").size(3).optional();
  s.real("stiffness", "N/m^1.5", "Hertz constant k of F = k delta^1.5 given directly (instead of the materials)").positive().optional();
  s.add("material.E", tendril::ParamType::RealList, "Pa", "Young's modulus of each body's contact surface (one value, or one per body; default: each body's own material)").optional();
  s.add("material.nu", tendril::ParamType::RealList, "-", "Poisson's ratio of each body (one value, or one per body; with the bodies' own material, used where the element has none)").defaults(std::vector<double>{1.0 / 3.0});
  s.real("wall.E", "Pa", "Young's modulus of the wall (default: rigid, infinite)").positive().optional();
  s.real("wall.nu", "-", "Poisson's ratio of the wall").greater_than(-1).less_than(0.5).defaults(1.0 / 3.0);
  s.real("friction.mu_s", "-", "static Coulomb coefficient; 0 runs no friction").at_least(0).defaults(0.0);
  s.real("friction.mu_d", "-", "dynamic Coulomb coefficient (default 0.9 mu_s)").at_least(0).optional();
  s.boolean("friction.latch_slip", "a contact that slips in an iteration of a step slides (mu_d) for the rest of it; "
                                   "false: Newton may cycle at the static limit (contact/law/README.md)").defaults(true);
  s.real("damping.restitution", "-", "Kelvin–Voigt dashpot set by a restitution coefficient in (0, 1]").greater_than(0).at_most(1).optional();
  s.real("damping.coefficient", "N s/m", "Kelvin–Voigt linear dashpot coefficient").at_least(0).optional();
  r.add_interaction("rigid_cavity",
                    "rigid wall (a spherical cavity or a plane): Hertz–Kelvin–Voigt normal force and Coulomb stick–slip friction at every node", s,
                    [](const tendril::InteractionArgs& a) { return std::make_unique<tendril::cavity::RigidCavity>(a); });
  // A short truss arc pushed through the wall; the cavity is fixed in space, so no rigid-motion check.
  r.add_sample("rigid_cavity",
               {"arc_through_wall",
                "bodies:\n"
                "  - name: arc\n    element: truss\n    material: {E: 1.0e6}\n    section: {A: 1.0e-4}\n"
                "    mesh: {generator: arc, radius: 1.02, angle: 1.0, elements: 4}\n"
                "interactions:\n  - {type: rigid_cavity, radius: 1.0, stiffness: 1.0e5}\n",
                0.005, false, 1e-6});
  // A subdivision shell: each node's wall contact acts at its limit point, shared by the
  // node's ring. The limit sphere of this level-1 net has a mean radius of 0.913, so part of
  // the limit points overlap the wall and part do not.
  r.add_sample("rigid_cavity",
               {"shell_limit_points_through_wall",
                "bodies:\n"
                "  - name: shell\n    element: loop_shell\n    material: {E: 1.0e6}\n    thickness: 0.01\n"
                "    mesh: {generator: icosphere, radius: 1.0, level: 1}\n"
                "interactions:\n  - {type: rigid_cavity, radius: 0.915, stiffness: 1.0e5}\n",
                0.005, false, 1e-6});
  // A beam pressed into an inclined infinite plane; the Hertz constant from the beam's own
  // material against an elastic wall.
  r.add_sample("rigid_cavity", {"beam_on_inclined_plane", R"(
bodies:
  - name: beam
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.3, 0.1, 0.02], [0.05, -0.05, 0.01], [0.35, 0.05, 0.07]], cells: [[0, 1], [1, 2]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: rigid_cavity, shape: plane, plane: {point: [0, 0, 0], normal: [0.1, -0.2, 1.0]}, wall: {E: 1.0e8, nu: 0.25}}
)", 0.005, false, 1e-6});
  // A beam lying across the rim and the corner of a finite plate (the rounded rim's field).
  r.add_sample("rigid_cavity", {"beam_over_plate_rim", R"(
bodies:
  - name: beam
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.2, 0.0, 0.03], [0.1, 0.05, 0.035], [0.32, 0.1, 0.02], [0.32, 0.32, 0.015]], cells: [[0, 1], [1, 2], [2, 3]]}
    material: {E: 1.0e7, nu: 0.3}
    section: {r: 0.05}
interactions:
  - {type: rigid_cavity, shape: plane, plane: {point: [0, 0, 0], normal: [0, 0, 1], size: [0.6, 0.6], axis: [1, 0, 0]}}
)", 0.002, false, 1e-6});
  // The inclined plane with stick friction and a restitution dashpot (non-conservative: the
  // tangent against the force). The anchors are fixed in space.
  r.add_sample("rigid_cavity", {"beam_on_plane_friction_damping", R"(
bodies:
  - name: beam
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.3, 0.1, 0.02], [0.05, -0.05, 0.01], [0.35, 0.05, 0.07]], cells: [[0, 1], [1, 2]]}
    material: {E: 1.0e7, nu: 0.3, rho: 1000}
    section: {r: 0.05}
interactions:
  - {type: rigid_cavity, shape: plane, plane: {normal: [0.1, -0.2, 1.0]}, friction: {mu_s: 0.5}, damping: {restitution: 0.5}}
)", 0.005, false, 1e-6});
  // A truss arc through the spherical wall with friction and a linear dashpot.
  r.add_sample("rigid_cavity",
               {"arc_through_wall_friction",
                "bodies:\n"
                "  - name: arc\n    element: truss\n    material: {E: 1.0e6}\n    section: {A: 1.0e-4}\n"
                "    mesh: {generator: arc, radius: 1.02, angle: 1.0, elements: 4}\n"
                "interactions:\n  - {type: rigid_cavity, radius: 1.0, stiffness: 1.0e5, material: {E: [1.0e6]},"
                " friction: {mu_s: 0.4, mu_d: 0.3}, damping: {coefficient: 2.0}}\n",
                0.005, false, 1e-6});
}

}  // namespace

TENDRIL_PLUGIN("rigid_cavity", register_types)
