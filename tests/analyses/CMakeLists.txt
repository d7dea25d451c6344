# Observer plugins, tested without an integrator: a hand-built model, a fake Run, the
# plugins loaded from the build tree through PluginLoader and Registry.
tendril_add_test(test_analyses SOURCES
  fixture.cpp mini_xml.cpp mini_json.cpp
  test_energy.cpp test_vtk.cpp test_summary.cpp test_probe.cpp test_failure.cpp
  test_base64.cpp ${PROJECT_SOURCE_DIR}/analyses/vtk/base64.cpp)
target_include_directories(test_analyses PRIVATE ${PROJECT_SOURCE_DIR}/analyses/vtk)
add_dependencies(test_analyses tendril_energy tendril_vtk tendril_summary tendril_probe)
