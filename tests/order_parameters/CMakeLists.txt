# Order parameters (analyses/order_parameters): the geometry functions on curves with known
# values, the phase classifier, and the observer through `tendril run` on small scenes.
tendril_add_test(test_order_parameters SOURCES test_turning_and_winding.cpp test_chirality_torsion.cpp test_phase.cpp test_far_distance.cpp test_coil_inclination.cpp
  test_observer_scene.cpp test_contact_fraction_scene.cpp LIBRARIES tendril_order_parameter_math)
target_compile_definitions(test_order_parameters PRIVATE TENDRIL_EXE="$<TARGET_FILE:tendril>")
add_dependencies(test_order_parameters tendril tendril_order_parameters tendril_reissner_beam tendril_static
  tendril_rigid_cavity tendril_energy tendril_hertz_coulomb tendril_loop_shell tendril_quantities tendril_summary)
