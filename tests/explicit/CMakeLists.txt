# Explicit (central difference) integrator tests: stability limit, rate, stable-step estimate.
tendril_add_test(explicit_dynamics_test SOURCES explicit_test.cpp LIBRARIES Eigen3::Eigen)
target_include_directories(explicit_dynamics_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/newmark)
target_compile_definitions(explicit_dynamics_test PRIVATE TENDRIL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(explicit_dynamics_test tendril_explicit tendril_newmark tendril_truss tendril_reissner_beam)
