// Plugin entry: registers the `order_parameters` observer.
#include <memory>
#include <numbers>

#include <tendril/plugin.hpp>

#include "order_parameters_observer.hpp"

namespace {

void register_types(tendril::Registry& r) {
  tendril::Schema s;
  s.string("body", "the filament (a beam body whose cells form one chain)").defaults(std::string("filament"));
  s.string("sheet", "the confining sheet body, for its membrane energy U_m").optional();
  s.boolean("compute.turning_disorder", "turning disorder D").defaults(true);
  s.boolean("compute.chirality", "chirality 1 - S (tube overlap with the mirror image)").defaults(true);
  s.boolean("compute.torsion", "torsional order <theta_3^2> L^2 from the nodal triads").defaults(true);
  s.boolean("compute.winding", "winding number and strands through a half-plane").defaults(true);
  s.boolean("compute.loops", "number of loops (arcs closed by one self-contact)").defaults(true);
  s.boolean("compute.far_distance", "smallest distance between centreline segments more than L/8 apart along the ring (first self-contact at 2r)").defaults(true);
  s.boolean("compute.coil_inclination", "coil inclination theta of the spiral (band half-width of the coil) and the coil's share of the length").defaults(true);
  s.boolean("compute.energies", "U_b, U_t, U_m in units of E_f I_f / R_f (needs material.E or EI)").defaults(true);
  s.boolean("compute.phase", "phase from D, 1 - S, torsion and winding").defaults(true);
  s.boolean("compute.contact_fraction", "sheet self-contact fraction Omega_c/Omega (from an interaction reporting self_contact_fraction.<sheet>)")
      .defaults(false);
  s.integer("chirality.every", "compute 1 - S on every k-th observation and the last (it is the costly one)").defaults(std::int64_t{1}).at_least(1);
  s.integer("chirality.resolution", "grid cells per tube radius for the overlap (error ~ 1/resolution^2)").defaults(std::int64_t(4)).at_least(1).at_most(32);
  s.real("coil.max_tilt", "rad", "coil inclination: a node belongs to the coil when its tangent is within this angle of its latitude circle")
      .defaults(20 * std::numbers::pi / 180)
      .positive()
      .less_than(std::numbers::pi / 2);
  s.real("loops.contact_gap", "-", "centrelines within 2 r (1 + gap) count as touching").defaults(0.05).non_negative();
  s.real("material.E", "Pa", "filament Young's modulus, for E_f I_f = E pi r^4 / 4").optional().positive();
  s.real("material.nu", "-", "filament Poisson's ratio, for G_f J_f").defaults(1.0 / 3.0).greater_than(-1.0).less_than(0.5);
  s.real("section.r", "m", "filament radius (default: the body's contact radius)").optional().positive();
  s.real("EI", "N m^2", "bending stiffness E_f I_f (instead of material.E)").optional().positive();
  s.real("GJ", "N m^2", "torsional stiffness G_f J_f (instead of material.E, nu)").optional().positive();
  s.real("R_f", "m", "effective filament radius (default L(0) / 2 pi of the reference configuration)").optional().positive();
  s.real("thresholds.disorder", "-", "phase: D below this is ordered (spiral)").defaults(0.2).non_negative();
  s.real("thresholds.chirality", "-", "phase: 1 - S above this is chiral (spiral)").defaults(0.05).non_negative();
  s.real("thresholds.contact_fraction", "-", "phase: Omega_c/Omega above this is warped").defaults(0.0).non_negative();
  s.real("thresholds.torsion", "-", "phase: <theta_3^2> L^2 above this is warped (pi^2: half a turn of uniform twist)")
      .defaults(std::numbers::pi * std::numbers::pi).non_negative();
  s.string("file", "CSV file, relative to the run's output folder").defaults(std::string("order_parameters.csv"));
  s.string("json", "JSON file with the last observed values").defaults(std::string("order_parameters.json"));
  s.real("flush_interval", "s", "least wall time between rewrites of the files (always written at the end)")
      .defaults(2.0)
      .non_negative();
  r.add_observer("order_parameters",
                 "the paper's order parameters of a ring filament (D, 1 - S, torsion, winding, loops, normalised "
                 "energies) and its phase, as CSV and JSON",
                 s, [](const tendril::ObserverArgs& a) -> std::unique_ptr<tendril::Observer> {
                   return std::make_unique<tendril::analyses::OrderParametersObserver>(a);
                 });
}

}  // namespace

TENDRIL_PLUGIN("order_parameters", register_types)
