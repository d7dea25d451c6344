// Registration of the "reissner_beam" element type: schema, factory, conformance samples.
#include <cmath>
#include <memory>
#include <numbers>

#include <tendril/plugin.hpp>

#include "reissner_beam_element.hpp"

namespace tendril::beam {
namespace {

Schema beam_schema() {
  Schema s;
  s.real("material.E", "Pa", "Young's modulus (circular section)").optional().positive();
  s.real("material.nu", "-", "Poisson's ratio; G = E / (2 (1 + nu))").defaults(1.0 / 3.0).greater_than(-1.0).less_than(0.5);
  s.real("material.rho", "kg/m^3", "mass density (circular section); 0: massless (statics only)").defaults(0.0).non_negative();
  s.string("section.type", "circular: from material and radius r; general: stiffnesses given directly")
      .one_of({"circular", "general"}).defaults(std::string("circular"));
  s.real("section.r", "m", "radius of the circular section; for a general section the contact radius")
      .optional().positive();
  s.real("section.kappa", "-", "shear correction factor (circular default: Cowper's 6(1+nu)/(7+6nu))")
      .optional().positive();
  s.real("section.EA", "N", "general section: axial stiffness").optional().positive();
  s.real("section.EI1", "N m^2", "general section: bending stiffness about the director d2").optional().positive();
  s.real("section.EI2", "N m^2", "general section: bending stiffness about the director d3").optional().positive();
  s.real("section.GJ", "N m^2", "general section: torsional stiffness").optional().positive();
  s.real("section.kGA", "N", "general section: shear stiffness (absent: shear-rigid, Euler-Bernoulli)").optional().positive();
  s.real("section.rhoA", "kg/m", "general section: mass per length").defaults(0.0).non_negative();
  s.real("section.rhoI", "kg m", "general section: rotary inertia per length about d2 and d3 (about d1: twice)")
      .defaults(0.0).non_negative();
  s.add("section.normal", ParamType::RealList, "-",
        "direction of the director d2 at the first node when the mesh has no orientations")
      .size(3).optional();
  s.string("mass_matrix", "translational mass: lumped or consistent (rotational inertia is lumped)")
      .one_of({"lumped", "consistent"}).defaults(std::string("lumped"));
  s.time_function("growth", "-", "reference length scale l(t) of the growing elements (paper: exp(lambda t))")
      .defaults(make_constant(1.0));
  s.string("reference",
           "stress-free shape: mesh (the meshed centreline and its triads) or straight (a naturally "
           "straight, untwisted rod bent into the mesh at t = 0, as the paper's filament)")
      .one_of({"mesh", "straight"}).defaults(std::string("mesh"));
  s.time_function("natural_curvature", "1/m",
                  "reference: straight only: natural curvature kappa0(t) about d3, bending d1 towards d2 "
                  "(towards the centre of a generated ring); 0 when absent")
      .optional();
  s.add("growth_zone.nodes", ParamType::IntegerList, "-",
        "only elements with both nodes in [first, last] grow (body-local node indices)").size(2).optional();
  s.add("growth_zone.arclength", ParamType::RealList, "m",
        "only elements whose reference midpoint arclength lies in [s0, s1] grow").size(2).optional();
  s.integer("injection.node",
            "growth by injection: the site (body-local node); the whole growth enters through the element "
            "that starts there, and elements of injection.element_size are inserted as it grows")
      .optional().non_negative();
  s.add("injection.near", ParamType::RealList, "m", "growth by injection: the site as the mesh node nearest to this point")
      .size(3).optional();
  s.real("injection.element_size", "m", "growth by injection: length h of the inserted elements (default: the mesh's mean)")
      .optional().positive();
  s.string("injection.sides",
           "growth by injection: both (the elements on both sides of the site grow, half each) or one "
           "(only the element that starts at the site)")
      .one_of({"both", "one"}).defaults(std::string("both"));
  s.boolean("parallel_assembly",
            "evaluate bodies of 512 elements or more with OpenMP threads (OMP_NUM_THREADS); "
            "worth it on an otherwise idle machine only")
      .defaults(false);
  return s;
}

std::unique_ptr<Element> make_beam(const ElementArgs& args) {
  const Params& p = args.params;
  BeamProperties b;
  if (p.string("section.type") == "circular") {
    if (!p.has("material.E")) throw InputError(p.origin(), "a circular section needs material.E");
    if (!p.has("section.r")) throw InputError(p.origin(), "a circular section needs section.r");
    const double E = p.real("material.E"), nu = p.real("material.nu"), r = p.real("section.r");
    const double rho = p.real("material.rho");
    const double G = E / (2 * (1 + nu));
    // Cowper (1966) for a solid circle unless given.
    const double kappa = p.has("section.kappa") ? p.real("section.kappa") : 6 * (1 + nu) / (7 + 6 * nu);
    const double A = std::numbers::pi * r * r, I = std::numbers::pi * std::pow(r, 4) / 4, J = 2 * I;
    b.stiffness = {E * A, G * J, E * I, E * I, kappa * G * A};
    b.contact_radius = r;
    b.contact_material = {E, nu};
    b.mass_per_length = rho * A;
    b.rotary_inertia[0] = rho * J;
    b.rotary_inertia[1] = b.rotary_inertia[2] = rho * I;
  } else {
    for (const char* k : {"section.EA", "section.EI1", "section.EI2", "section.GJ"})
      if (!p.has(k)) throw InputError(p.origin(), std::string("a general section needs ") + k);
    b.stiffness = {p.real("section.EA"), p.real("section.GJ"), p.real("section.EI1"), p.real("section.EI2"),
                   p.has("section.kGA") ? p.real("section.kGA") : 0.0};
    b.contact_radius = p.has("section.r") ? p.real("section.r") : 0.0;
    if (p.has("material.E")) b.contact_material = {p.real("material.E"), p.real("material.nu")};
    b.mass_per_length = p.real("section.rhoA");
    b.rotary_inertia[0] = 2 * p.real("section.rhoI");
    b.rotary_inertia[1] = b.rotary_inertia[2] = p.real("section.rhoI");
  }
  b.consistent_mass = p.string("mass_matrix") == "consistent";
  if (p.boolean("parallel_assembly")) b.parallel_threshold = 512;
  b.growth = p.time_function("growth");
  if (p.string("reference") == "straight") b.reference = Reference::Straight;
  if (p.has("natural_curvature")) {
    if (b.reference != Reference::Straight)
      throw InputError(p.where("natural_curvature"),
                       "natural_curvature needs reference: straight (a mesh reference is stress-free as meshed)");
    b.natural_curvature = p.time_function("natural_curvature");
  }
  if (p.has("growth_zone.nodes")) {
    const auto& n = p.integers("growth_zone.nodes");
    if (n[0] > n[1]) throw InputError(p.where("growth_zone.nodes"), "needs first <= last");
    b.growth_nodes = {int(n[0]), int(n[1])};
  }
  if (p.has("growth_zone.arclength")) {
    const auto& s = p.reals("growth_zone.arclength");
    if (s[0] > s[1]) throw InputError(p.where("growth_zone.arclength"), "needs s0 <= s1");
    b.growth_arclength = {s[0], s[1]};
  }
  if (p.has("injection.node") || p.has("injection.near") || p.has("injection.element_size")) {
    // (injection.sides alone, at its default, does not ask for injection)
    const SourceLocation where = p.where(p.has("injection.node") ? "injection.node"
                                         : p.has("injection.near") ? "injection.near" : "injection.element_size");
    if (p.has("injection.node") == p.has("injection.near"))
      throw InputError(where, "growth by injection needs its site: exactly one of injection.node and injection.near");
    if (b.reference != Reference::Straight)
      throw InputError(where, "growth by injection needs reference: straight (inserted elements are straight and untwisted when stress-free)");
    if (b.growth_nodes || b.growth_arclength)
      throw InputError(where, "growth by injection and growth_zone exclude each other (injection grows at its site only)");
    Injection inj;
    if (p.has("injection.node")) {
      inj.site = int(p.integer("injection.node"));
      if (inj.site >= args.mesh.num_nodes())
        throw InputError(p.where("injection.node"), "node " + std::to_string(inj.site) + " is not in the mesh (" +
                                                        std::to_string(args.mesh.num_nodes()) + " nodes)");
    } else {
      const auto& c = p.reals("injection.near");
      double best = 1e300;
      for (int i = 0; i < args.mesh.num_nodes(); ++i) {
        const auto& x = args.mesh.nodes[i];
        const double d = std::hypot(x[0] - c[0], x[1] - c[1], x[2] - c[2]);
        if (d < best) best = d, inj.site = i;
      }
    }
    if (p.has("injection.element_size")) inj.element_size = p.real("injection.element_size");
    inj.both_sides = p.string("injection.sides") == "both";
    b.injection = inj;
  }
  if (p.has("section.normal")) {
    const auto& n = p.reals("section.normal");
    const Vec3 v(n[0], n[1], n[2]);
    if (!(v.norm() > 0)) throw InputError(p.where("section.normal"), "must not be zero");
    b.normal = v.normalized();
  }
  return std::make_unique<ReissnerBeamElement>(args, std::move(b));
}

void register_types(Registry& r) {
  r.add_element("reissner_beam",
                "co-rotational shear-deformable (Timoshenko, locking-free) 3D beam, 6 DOFs per node, growing; "
                "energy parts bending, torsion, axial, shear",
                beam_schema(), make_beam);

  // One oblique element, no symmetry to hide a wrong sign; thick enough that shear matters.
  r.add_sample("reissner_beam", {"single_element_3d", R"(
bodies:
  - name: beam
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0, 0, 0], [0.6, 0.3, -0.2]], cells: [[0, 1]]}
    material: {E: 2.0e9, nu: 0.3, rho: 1000}
    section: {r: 0.05}
)", 5e-2});
  // A short curved, twisted 3-element beam with a general (anisotropic) section, growing,
  // with consistent mass: shared nodes, reference curvature and twist, l(t) and mass().
  r.add_sample("reissner_beam", {"curved_three_elements", R"(
bodies:
  - name: beam
    element: reissner_beam
    mesh:
      generator: explicit
      nodes: [[0, 0, 0], [0.3, 0.1, 0.02], [0.55, 0.3, 0.08], [0.7, 0.55, 0.2]]
      cells: [[0, 1], [1, 2], [2, 3]]
    section: {type: general, EA: 3.0e5, EI1: 40.0, EI2: 25.0, GJ: 30.0, kGA: 1.0e5, r: 0.01, rhoA: 0.3, rhoI: 1.0e-5}
    mass_matrix: consistent
    growth: {type: linear, value0: 1.0, slope: 0.1}
)", 5e-2});
  // A closed ring from the kernel's generator (reference triads computed by the element).
  r.add_sample("reissner_beam", {"ring_eight_elements", R"(
bodies:
  - name: ring
    element: reissner_beam
    mesh: {generator: ring, radius: 0.1, elements: 8, perturbation: 0.005, seed: 3}
    material: {E: 1.0e9, rho: 1000}
    section: {r: 0.005}
)", 5e-2});
  // The paper's filament: a naturally straight rod closed into a (perturbed) ring, so every
  // element carries the ring's bending and the tangent includes the prestress terms.
  r.add_sample("reissner_beam", {"straight_reference_ring", R"(
bodies:
  - name: ring
    element: reissner_beam
    mesh: {generator: ring, radius: 0.1, elements: 8, perturbation: 0.005, seed: 5}
    material: {E: 1.0e9, rho: 1000}
    section: {r: 0.005}
    reference: straight
    growth: {type: linear, value0: 1.0, slope: 0.2}
)", 5e-2});
  // Growth by injection: the two elements at node 0 carry the whole growth (their lengths
  // l(t) L0 minus the rest, halved), the others keep theirs.
  r.add_sample("reissner_beam", {"straight_reference_injection", R"(
bodies:
  - name: ring
    element: reissner_beam
    mesh: {generator: ring, radius: 0.1, elements: 8, perturbation: 0.005, seed: 11}
    material: {E: 1.0e9, rho: 1000}
    section: {r: 0.005}
    reference: straight
    growth: {type: linear, value0: 1.0, slope: 0.2}
    injection: {node: 0, element_size: 0.06}
)", 5e-2});
  // An overcurved, growing rod whose natural curvature changes in time, with an anisotropic
  // section: the stress-free local rotations -/+ kappa0(t) L(t) / 2 enter every term.
  r.add_sample("reissner_beam", {"straight_reference_natural_curvature", R"(
bodies:
  - name: beam
    element: reissner_beam
    mesh:
      generator: explicit
      nodes: [[0, 0, 0], [0.3, 0.1, 0.02], [0.55, 0.3, 0.08], [0.7, 0.55, 0.2]]
      cells: [[0, 1], [1, 2], [2, 3]]
    section: {type: general, EA: 3.0e5, EI1: 40.0, EI2: 25.0, GJ: 30.0, kGA: 1.0e5, r: 0.01}
    reference: straight
    natural_curvature: {type: linear, value0: 2.0, slope: 1.5}
    growth: {type: linear, value0: 1.0, slope: 0.1}
)", 5e-2});
}

}  // namespace
}  // namespace tendril::beam

TENDRIL_PLUGIN("reissner_beam", tendril::beam::register_types)
