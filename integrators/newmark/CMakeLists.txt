# The "newmark" integrator plugin; shares settings, inertia, checkpoints and energies with
# "explicit" through tendril_dynamics_common (integrators/dynamics_common).
tendril_add_plugin(newmark
  SOURCES newmark_plugin.cpp newmark_integrator.cpp newmark_step.cpp newmark_settings.cpp preconditioned_gmres.cpp
  TYPES "integrator newmark"
  LIBRARIES tendril_dynamics_common Eigen3::Eigen)
