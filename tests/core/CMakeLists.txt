# Kernel tests: rotations, time functions, parameters, scene validation and --set, model and
# system assembly, mesh generators, plugin loading (with the broken libraries of
# tests/plugins_bad, which adds its targets as dependencies of test_core).
tendril_add_test(test_core SOURCES
  test_contributions.cpp
  node_contact.cpp
  test_step_transaction.cpp
  test_contact_geometry.cpp
  test_nonsymmetric.cpp
  test_so3.cpp
  test_time_function.cpp
  test_column_table.cpp
  test_params.cpp
  test_scene_errors.cpp
  test_overrides.cpp
  test_scene_parameters.cpp
  test_model_system.cpp
  test_mesh_generators.cpp
  test_plugin_loader.cpp)
target_compile_definitions(test_core PRIVATE TENDRIL_TEST_PLUGIN_ROOT="${CMAKE_BINARY_DIR}/test_plugins")
# Scenes in these tests name the truss element, the energy observer and the static integrator.
foreach(plugin tendril_truss tendril_energy tendril_static)
  if(TARGET ${plugin})
    add_dependencies(test_core ${plugin})
  endif()
endforeach()
