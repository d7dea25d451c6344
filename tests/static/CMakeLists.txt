# Static integrator tests: equilibrium paths with closed forms, run through the kernel.
tendril_add_test(static_von_mises_test SOURCES von_mises_truss_test.cpp)
add_dependencies(static_von_mises_test tendril_truss tendril_static)

tendril_add_test(static_settings_test SOURCES settings_test.cpp)
add_dependencies(static_settings_test tendril_truss tendril_static)

tendril_add_test(static_shallow_dome_test SOURCES shallow_dome_test.cpp)
add_dependencies(static_shallow_dome_test tendril_truss tendril_static)
