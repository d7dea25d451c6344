# The static integrator plugin: libtendril_static.so and its manifest.
tendril_add_plugin(static
  SOURCES static_plugin.cpp static_integrator.cpp newton.cpp path_methods.cpp settings.cpp control_dof.cpp rigid_modes.cpp
  TYPES "integrator static")
