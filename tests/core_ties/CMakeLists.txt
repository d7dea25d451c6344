# Ties (linear multi-point constraints): Model/System algebra on spring models, and truss
# scenes through the scene loader and the static integrator against closed forms.
tendril_add_test(core_ties_test
  SOURCES test_tie_system.cpp test_tie_scenes.cpp ${PROJECT_SOURCE_DIR}/tests/core/test_contributions.cpp)
target_include_directories(core_ties_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/core ${PROJECT_SOURCE_DIR}/tests/static)
foreach(plugin tendril_truss tendril_static)
  add_dependencies(core_ties_test ${plugin})
endforeach()
