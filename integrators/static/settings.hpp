#pragma once
// Parameters of the "static" integrator, read once from the checked scene Params.
#include <array>
#include <optional>
#include <string>

#include <tendril/params.hpp>

namespace tendril::statics {

enum class Method { Load, Displacement, ArcLength };
enum class PredictorSign { PreviousIncrement, Determinant };

// Which DOF displacement control follows (and stop.displacement watches), as the scene names
// it; resolved to an equation when the model is known (control_dof.hpp).
struct ControlSpec {
  std::optional<int> node;                 // global node index, or body-local with `body`
  std::optional<std::array<double, 3>> near;
  std::string body;                        // "" = any body
  std::string dof;                         // ux | uy | uz ("" when no control is given)
  SourceLocation where;                    // for errors found when resolving
  bool given() const { return node || near; }
};

struct StaticSettings {
  Method method = Method::Load;
  double t_end = 1.0;
  int steps = 10;
  std::optional<double> increment;       // Δt (load) or Δu (displacement), signed for Δu
  bool adaptive = true;
  std::optional<double> min_increment, max_increment;
  int max_iterations = 20;
  double tolerance = 1e-8;               // relative residual, 0 = not checked
  double increment_tolerance = 0.0;      // relative Newton correction, 0 = not checked
  bool line_search = true;
  int desired_iterations = 5;
  int max_steps = 1000;
  ControlSpec control;
  std::optional<double> stop_displacement;
  // arc length
  std::optional<double> arc_initial;
  bool arc_spherical = true;
  std::optional<double> arc_load_scale;  // ψ, m per unit t
  PredictorSign predictor = PredictorSign::PreviousIncrement;
  // The least t the arc-length path may reach (arc_length.t_min); unset: the start when the
  // rate is a finite difference (growth or prescribed motion drive the path), else no bound.
  std::optional<double> arc_t_min;
  // dR/dt from the loads' time functions (exact when only loads depend on t), or by a
  // finite difference in t of the whole residual (also growth, prescribed motion).
  bool rate_by_difference = false;
  // Tangent: a new factorization every Newton iteration, or the last one kept while the
  // residual contracts (modified Newton with automatic refresh, newton.hpp).
  bool reuse_tangent = false;
  double reuse_contraction = 0.25;
  bool refactor_each_step = false;
};

Schema static_schema();
// Reads and cross-checks (throws InputError naming the key).
StaticSettings read_settings(const Params& params);

}  // namespace tendril::statics
