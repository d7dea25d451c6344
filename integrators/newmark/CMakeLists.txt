# Dynamics: a support library shared by the "newmark" and "explicit" integrators (settings,
# inertia collection, checkpoints, energies), and the "newmark" plugin.
add_library(tendril_dynamics_common STATIC
  common/dynamics_settings.cpp common/inertia.cpp common/checkpoint.cpp common/dynamics_run.cpp)
target_include_directories(tendril_dynamics_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(tendril_dynamics_common PUBLIC tendril_core Eigen3::Eigen)
set_target_properties(tendril_dynamics_common PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

tendril_add_plugin(newmark
  SOURCES newmark_plugin.cpp newmark_integrator.cpp newmark_step.cpp newmark_settings.cpp
  TYPES "integrator newmark"
  LIBRARIES tendril_dynamics_common Eigen3::Eigen)
