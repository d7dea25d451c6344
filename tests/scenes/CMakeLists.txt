# Regression runs of the shipped scenes.
tendril_add_test(test_scenes SOURCES default_scene_test.cpp shipped_scenes_test.cpp)
target_compile_definitions(test_scenes PRIVATE TENDRIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_scenes tendril_reissner_beam tendril_truss tendril_loop_shell tendril_rigid_cavity tendril_static
  tendril_energy tendril_probe tendril_quantities tendril_vtk tendril_summary)
