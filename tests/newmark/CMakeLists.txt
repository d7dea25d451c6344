# Newmark integrator tests (and, through newmark and explicit, their shared library
# integrators/dynamics_common): closed forms and measured rates, run through the kernel.
foreach(t oscillator rotation stiff step_control gyroscopic generalized_alpha)
  tendril_add_test(newmark_${t}_test SOURCES ${t}_test.cpp LIBRARIES Eigen3::Eigen)
  target_compile_definitions(newmark_${t}_test PRIVATE TENDRIL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/out")
  add_dependencies(newmark_${t}_test tendril_newmark tendril_truss tendril_reissner_beam tendril_dynamics)
  if(TARGET tendril_explicit)
    add_dependencies(newmark_${t}_test tendril_explicit)
  endif()
endforeach()

# The growth-to-contact measurement as a program (not a test): prints l*, steps, factorizations.
add_executable(newmark_growth_measure growth_contact_main.cpp)
target_link_libraries(newmark_growth_measure PRIVATE tendril_core)
target_include_directories(newmark_growth_measure PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(newmark_growth_measure tendril_newmark tendril_static tendril_reissner_beam tendril_rigid_cavity)

# The Krylov solver of newton: krylov, on matrices with known spectra.
tendril_add_test(newmark_gmres_test SOURCES gmres_test.cpp ${PROJECT_SOURCE_DIR}/integrators/newmark/preconditioned_gmres.cpp)
target_include_directories(newmark_gmres_test PRIVATE ${PROJECT_SOURCE_DIR}/integrators/newmark)

tendril_add_test(newmark_growth_contact_test SOURCES growth_contact_test.cpp)
add_dependencies(newmark_growth_contact_test tendril_newmark tendril_static tendril_reissner_beam tendril_rigid_cavity)

# Through the command line (a separate process).
tendril_add_test(newmark_cli_rejections_test SOURCES cli_rejections_test.cpp)
target_compile_definitions(newmark_cli_rejections_test PRIVATE TENDRIL_EXE="$<TARGET_FILE:tendril>"
                           TENDRIL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(newmark_cli_rejections_test tendril tendril_newmark tendril_reissner_beam)
