#include "dynamics_settings.hpp"

#include <limits>
#include <sstream>

namespace tendril::dynamics {
namespace {

std::optional<double> optional_real(const Params& p, const std::string& key) {
  return p.has(key) ? std::optional<double>(p.real(key)) : std::nullopt;
}
std::array<double, 3> vec3(const Params& p, const std::string& key) {
  const auto& v = p.reals(key);
  return {v[0], v[1], v[2]};
}

std::string num_text(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

}  // namespace

void add_common_schema(Schema& s) {
  s.real("t_end", "s", "end time").defaults(1.0);
  s.real("dt", "s", "initial (newmark) or fixed time step; explicit: default is the estimated stable step")
      .optional()
      .positive();
  s.real("dt_min", "s", "smallest step: the run stops with an error below it (default 1e-6 dt)").optional().positive();
  s.real("dt_max", "s", "largest step (default 100 dt)").optional().positive();
  s.integer("max_steps", "stop after this many accepted steps (counted from the start, also across resumes)")
      .defaults(std::int64_t(1000000))
      .at_least(1);
  s.real("wall_time", "s", "stop (with a checkpoint) after this much wall-clock time").optional().positive();
  s.time_function("stop_when.function", "", "stop once this time function reaches stop_when.reaches "
                                            "(e.g. the growth law l(t))")
      .optional();
  s.real("stop_when.reaches", "", "value of stop_when.function at which the run stops").optional();
  s.add("initial.velocity", ParamType::RealList, "m/s", "initial rigid translation velocity of the free DOFs")
      .size(3)
      .defaults(std::vector<double>{0, 0, 0});
  s.add("initial.angular_velocity", ParamType::RealList, "rad/s",
        "initial rigid angular velocity (spatial): v = omega x (X - center), nodal spin omega")
      .size(3)
      .defaults(std::vector<double>{0, 0, 0});
  s.add("initial.center", ParamType::RealList, "m", "centre of the initial rigid rotation")
      .size(3)
      .defaults(std::vector<double>{0, 0, 0});
  s.string("initial.body", "give the initial velocity only to this body (default: all)").optional();
  s.real("damping.mass", "1/s", "Rayleigh mass-proportional coefficient a0 (C = a0 M + a1 K)").defaults(0.0).non_negative();
  s.real("damping.stiffness", "s", "Rayleigh stiffness-proportional coefficient a1 (K: the tangent at the "
                                   "step's predictor)")
      .defaults(0.0)
      .non_negative();
  s.real("damping.ratio", "-", "damping ratio of the lowest mode, by mass-proportional damping a0 = 2 ratio "
                               "omega1 (replaces damping.mass)")
      .optional()
      .non_negative()
      .less_than(1.0);
  s.real("damping.frequency", "rad/s", "omega1 for damping.ratio (default: lowest eigenfrequency at the "
                                       "initial state by inverse iteration)")
      .optional()
      .positive();
  s.boolean("checkpoint", "write a full-precision checkpoint into the output folder when the run stops")
      .defaults(true);
  s.string("checkpoint_file", "checkpoint file name inside the output folder").defaults(std::string("checkpoint.txt"));
  s.integer("checkpoint_every.steps", "also write a checkpoint every N accepted steps while running (0: not by "
                                      "step count), as <checkpoint_file stem>.<step><extension>, e.g. checkpoint.000120.txt")
      .defaults(std::int64_t(0))
      .non_negative();
  s.real("checkpoint_every.minutes", "min", "also write a periodic checkpoint after this much wall-clock time since "
                                            "the last one (0: not by time)")
      .defaults(10.0)
      .non_negative();
  s.integer("checkpoint_keep", "periodic checkpoints kept in the output folder: older ones are removed")
      .defaults(std::int64_t(2))
      .at_least(1);
  s.string("resume_from", "continue from this checkpoint file (state, step size, counters, histories)").optional();
  s.real("length_scale", "m", "length that scales translational error estimates (default: the model's "
                              "bounding-box diagonal)")
      .optional()
      .positive();
}

CommonSettings read_common(const Params& p) {
  CommonSettings s;
  s.t_end = p.real("t_end");
  s.dt = optional_real(p, "dt");
  s.dt_min = optional_real(p, "dt_min");
  s.dt_max = optional_real(p, "dt_max");
  s.max_steps = int(p.integer("max_steps"));
  s.wall_time = optional_real(p, "wall_time");
  if (p.has("stop_when.function") != p.has("stop_when.reaches"))
    throw InputError(p.has("stop_when.function") ? p.where("stop_when.function") : p.where("stop_when.reaches"),
                     "stop_when needs both function and reaches");
  if (p.has("stop_when.function")) {
    s.stop_function = p.time_function("stop_when.function");
    s.stop_value = p.real("stop_when.reaches");
  }
  s.initial.velocity = vec3(p, "initial.velocity");
  s.initial.angular_velocity = vec3(p, "initial.angular_velocity");
  s.initial.center = vec3(p, "initial.center");
  if (p.has("initial.body")) s.initial.body = p.string("initial.body");
  s.damping.mass = p.real("damping.mass");
  s.damping.stiffness = p.real("damping.stiffness");
  if (p.has("damping.ratio")) {
    if (s.damping.mass > 0)
      throw InputError(p.where("damping.ratio"), "give damping.ratio or damping.mass, not both");
    s.damping.ratio = p.real("damping.ratio");
  }
  if (p.has("damping.frequency")) {
    if (!s.damping.ratio) throw InputError(p.where("damping.frequency"), "damping.frequency is used only with damping.ratio");
    s.damping.frequency = p.real("damping.frequency");
  }
  s.write_checkpoint = p.boolean("checkpoint");
  s.checkpoint_file = p.string("checkpoint_file");
  if (s.checkpoint_file.empty() || s.checkpoint_file.find('/') != std::string::npos)
    throw InputError(p.where("checkpoint_file"), "must be a plain file name (it is written into the output folder)");
  s.checkpoint_every_steps = int(p.integer("checkpoint_every.steps"));
  s.checkpoint_every_minutes = p.real("checkpoint_every.minutes");
  s.checkpoint_keep = int(p.integer("checkpoint_keep"));
  if (p.has("resume_from")) s.resume_from = p.string("resume_from");
  s.length_scale = optional_real(p, "length_scale");
  if (s.dt_min && s.dt_max && *s.dt_min > *s.dt_max)
    throw InputError(p.where("dt_min"), "dt_min is larger than dt_max");
  if (s.dt && s.dt_max && *s.dt > *s.dt_max) throw InputError(p.where("dt"), "dt is larger than dt_max");
  // The smallest step must still advance the clock at t_end: a step that rounds to nothing
  // (dt: 5e-324, whose default dt_min = 1e-6 dt underflows to 0) could be retried forever.
  auto check_step = [&](double h, const std::string& key, const std::string& what) {
    if (!(h >= std::numeric_limits<double>::min()) || !(s.t_end + h > s.t_end) || !(-s.t_end + h > -s.t_end))
      throw InputError(p.where(key), what + " = " + num_text(h) + " is too small to advance the time at t_end = " +
                                         num_text(s.t_end) + " in double precision");
  };
  if (s.dt_min) check_step(*s.dt_min, "dt_min", "dt_min");
  else if (s.dt) check_step(1e-6 * *s.dt, "dt", "the default dt_min = 1e-6 dt");
  if (s.dt) check_step(*s.dt, "dt", "dt");
  return s;
}

}  // namespace tendril::dynamics
