#include "settings.hpp"

namespace tendril::statics {

Schema static_schema() {
  Schema s;
  s.string("method",
           "load: Newton at prescribed increments of t; displacement: a control DOF follows "
           "prescribed increments and t is solved for; arc_length: Crisfield arc length in (q, t)")
      .one_of({"load", "displacement", "arc_length"})
      .defaults(std::string("load"));
  s.real("t_end", "-", "final pseudo-time (load factor); every method stops when t reaches it")
      .defaults(1.0);
  s.integer("steps", "number of increments: the initial increment is t_end/steps (load, arc_length) "
                     "or stop.displacement/steps (displacement)")
      .defaults(std::int64_t(10))
      .at_least(1);
  s.real("increment", "", "initial increment: of t (load) or of the control displacement in m "
                          "(displacement, signed); overrides steps")
      .optional();
  s.boolean("adaptive", "adapt increments to the Newton iteration count (else keep them fixed, "
                        "cutting only failed steps)")
      .defaults(true);
  s.real("min_increment", "", "smallest increment before the run stops with an error "
                              "(default 1e-6 x the initial increment)")
      .optional()
      .positive();
  s.real("max_increment", "", "largest increment (default: 10 x the initial increment)")
      .optional()
      .positive();
  s.integer("max_iterations", "Newton iterations per step before the step is cut back")
      .defaults(std::int64_t(20))
      .at_least(1);
  s.real("tolerance", "-", "converged when |f_ext - g| <= tolerance * max(|f_ext|, |g incl. "
                           "reactions|); 0 disables this test")
      .defaults(1e-8)
      .non_negative();
  s.real("increment_tolerance", "-", "converged when the Newton correction <= this times the "
                                     "step's increment; 0 disables this test")
      .defaults(0.0)
      .non_negative();
  s.boolean("line_search", "retry a step that full Newton steps did not solve with a line search on the energy slope dq.R, before cutting the increment").defaults(true);
  s.integer("desired_iterations", "Newton iterations per step that adaptive stepping aims at")
      .defaults(std::int64_t(5))
      .at_least(1);
  s.integer("max_steps", "stop after this many accepted steps").defaults(std::int64_t(1000)).at_least(1);
  s.integer("control.node", "control node (global index, or index within control.body)")
      .optional()
      .non_negative();
  s.add("control.near", ParamType::RealList, "m", "control node: the node nearest to this point")
      .optional()
      .size(3);
  s.string("control.body", "restrict control.node / control.near to this body").optional();
  s.string("control.dof", "controlled displacement component").one_of({"ux", "uy", "uz"}).optional();
  s.real("stop.displacement", "m", "stop when the control displacement reaches this value "
                                   "(displacement control: the target)")
      .optional();
  s.real("arc_length.initial", "", "initial arc length (default: the length of the tangent "
                                   "predictor for the increment t_end/steps)")
      .optional()
      .positive();
  s.string("arc_length.type", "spherical: |dq|^2 + psi^2 dt^2 = ds^2; cylindrical: psi = 0")
      .one_of({"spherical", "cylindrical"})
      .defaults(std::string("spherical"));
  s.real("arc_length.load_scale", "m", "psi, the displacement per unit t weighing the load "
                                       "factor (default: the initial tangent displacement per unit t)")
      .optional()
      .non_negative();
  s.string("arc_length.predictor", "sign of the predictor: previous_increment (continue in the "
                                   "direction of the last step) or determinant (sign of det K)")
      .one_of({"previous_increment", "determinant"})
      .defaults(std::string("previous_increment"));
  s.real("arc_length.t_min", "", "the least t the path may reach: an accepted arc below it stops the run with an "
                                 "error (default: the start t with load_rate: finite_difference, where a path "
                                 "running back below its start undoes the growth that drives it; no bound with "
                                 "load_rate: loads, whose loads may reverse along a snap-through)")
      .optional();
  s.string("load_rate", "dR/dt for displacement and arc-length control: loads (d f_ext/dt of the "
                        "loads' time functions) or finite_difference (of the whole residual in t; "
                        "needed when growth or prescribed displacements drive the path)")
      .one_of({"loads", "finite_difference"})
      .defaults(std::string("loads"));
  s.string("tangent", "full: assemble and factorize the tangent in every Newton iteration; reuse: "
                     "keep the last factorization, across iterations and steps, and assemble forces "
                     "only, until the residual contracts by less than tangent_reuse.contraction in an "
                     "iteration, a step fails, or arc_length's determinant predictor needs the inertia "
                     "(modified Newton with automatic refresh)")
      .one_of({"full", "reuse"})
      .defaults(std::string("full"));
  s.real("tangent_reuse.contraction", "-", "with tangent: reuse, factorize anew when |R_k| > "
                                           "contraction * |R_k-1| (0 < contraction < 1)")
      .defaults(0.25)
      .positive();
  s.boolean("tangent_reuse.every_step", "with tangent: reuse, also factorize at the first iteration "
                                        "of every step")
      .defaults(false);
  return s;
}

namespace {
std::optional<double> optional_real(const Params& p, const std::string& key) {
  return p.has(key) ? std::optional<double>(p.real(key)) : std::nullopt;
}
}  // namespace

StaticSettings read_settings(const Params& p) {
  StaticSettings s;
  const std::string& method = p.string("method");
  s.method = method == "load" ? Method::Load : method == "displacement" ? Method::Displacement
                                                                         : Method::ArcLength;
  s.t_end = p.real("t_end");
  s.steps = int(p.integer("steps"));
  s.increment = optional_real(p, "increment");
  s.adaptive = p.boolean("adaptive");
  s.min_increment = optional_real(p, "min_increment");
  s.max_increment = optional_real(p, "max_increment");
  s.max_iterations = int(p.integer("max_iterations"));
  s.tolerance = p.real("tolerance");
  s.increment_tolerance = p.real("increment_tolerance");
  s.line_search = p.boolean("line_search");
  s.desired_iterations = int(p.integer("desired_iterations"));
  s.max_steps = int(p.integer("max_steps"));
  if (p.has("control.node")) s.control.node = int(p.integer("control.node"));
  if (p.has("control.near")) {
    const auto& v = p.reals("control.near");
    s.control.near = std::array<double, 3>{v[0], v[1], v[2]};
  }
  if (p.has("control.body")) s.control.body = p.string("control.body");
  if (p.has("control.dof")) s.control.dof = p.string("control.dof");
  s.control.where = p.has("control.node") ? p.where("control.node")
                    : p.has("control.near") ? p.where("control.near")
                                            : p.origin();
  s.stop_displacement = optional_real(p, "stop.displacement");
  s.arc_initial = optional_real(p, "arc_length.initial");
  s.arc_spherical = p.string("arc_length.type") == "spherical";
  s.arc_load_scale = optional_real(p, "arc_length.load_scale");
  s.arc_t_min = optional_real(p, "arc_length.t_min");
  s.predictor = p.string("arc_length.predictor") == "determinant" ? PredictorSign::Determinant
                                                                   : PredictorSign::PreviousIncrement;

  s.rate_by_difference = p.string("load_rate") == "finite_difference";
  s.reuse_tangent = p.string("tangent") == "reuse";
  s.reuse_contraction = p.real("tangent_reuse.contraction");
  s.refactor_each_step = p.boolean("tangent_reuse.every_step");

  // Cross-checks the schema cannot express.
  if (s.tolerance == 0.0 && s.increment_tolerance == 0.0)
    throw InputError(p.where("tolerance"), "tolerance and increment_tolerance are both 0: Newton could never converge");
  if (s.control.node && s.control.near)
    throw InputError(p.where("control.near"), "give either control.node or control.near, not both");
  if (s.control.given() && s.control.dof.empty())
    throw InputError(s.control.where, "control.dof (ux, uy or uz) is required with a control node");
  if (s.method == Method::Displacement) {
    if (!s.control.given())
      throw InputError(p.where("method"), "method: displacement needs control.node or control.near and control.dof");
    if (!s.increment && !s.stop_displacement)
      throw InputError(p.where("method"), "method: displacement needs increment or stop.displacement");
    if (s.increment && *s.increment == 0.0)
      throw InputError(p.where("increment"), "the displacement increment must not be 0");
    if (s.increment && s.stop_displacement && (*s.increment) * (*s.stop_displacement) < 0.0)
      throw InputError(p.where("increment"), "increment points away from stop.displacement");
  } else if (s.increment && *s.increment <= 0.0) {
    throw InputError(p.where("increment"), "the load increment must be > 0");
  }
  if (s.stop_displacement && !s.control.given())
    throw InputError(p.where("stop.displacement"), "stop.displacement needs control.node or control.near and control.dof");
  if (!(s.reuse_contraction < 1.0))
    throw InputError(p.where("tangent_reuse.contraction"), "must be below 1: a residual that does not shrink "
                                                            "must ask for a new factorization");
  if (s.min_increment && s.max_increment && *s.min_increment > *s.max_increment)
    throw InputError(p.where("min_increment"), "min_increment is larger than max_increment");
  if (s.desired_iterations > s.max_iterations)
    throw InputError(p.where("desired_iterations"), "desired_iterations (" + std::to_string(s.desired_iterations) +
                                                        ") is more than max_iterations (" + std::to_string(s.max_iterations) +
                                                        "): adaptive stepping would aim at steps Newton must give up on");
  return s;
}

}  // namespace tendril::statics
