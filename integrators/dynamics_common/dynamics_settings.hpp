#pragma once
// Parameters shared by the dynamic integrators ("newmark", "explicit"): time span and step
// bounds, stop conditions, initial velocities, Rayleigh damping, checkpoint and resume.
#include <array>
#include <optional>
#include <string>

#include <tendril/params.hpp>

namespace tendril::dynamics {

struct InitialVelocity {
  std::array<double, 3> velocity{0, 0, 0};          // rigid translation, m/s
  std::array<double, 3> angular_velocity{0, 0, 0};  // rigid rotation, rad/s (spatial)
  std::array<double, 3> center{0, 0, 0};            // the rotation's centre, m
  std::string body;                                 // "" = every body
};

// Rayleigh damping C = mass M + stiffness K (Caughey 1960). `ratio` is the convenience
// form: a mass-proportional coefficient 2 ζ ω1 that gives the lowest mode the ratio ζ.
struct Damping {
  double mass = 0.0;       // 1/s
  double stiffness = 0.0;  // s
  std::optional<double> ratio;
  std::optional<double> frequency;  // ω1 in rad/s; estimated by inverse iteration if absent
  bool any() const { return mass > 0 || stiffness > 0 || ratio; }
};

struct CommonSettings {
  double t_end = 1.0;
  std::optional<double> dt, dt_min, dt_max;
  int max_steps = 1000000;
  std::optional<double> wall_time;     // s
  TimeFunctionPtr stop_function;       // stop once stop_function(t) >= stop_value
  double stop_value = 0.0;
  InitialVelocity initial;
  Damping damping;
  bool write_checkpoint = true;
  std::string checkpoint_file = "checkpoint.txt";
  int checkpoint_every_steps = 0;         // periodic checkpoints (checkpoint.hpp); 0: off
  double checkpoint_every_minutes = 10.0;  // 0: off
  int checkpoint_keep = 2;
  std::string resume_from;             // "" = start from the scene's initial state
  std::optional<double> length_scale;  // m, scales translational error estimates
};

void add_common_schema(Schema& s);
CommonSettings read_common(const Params& p);

}  // namespace tendril::dynamics
