# Unit and benchmark-problem tests of the reissner_beam element (fast; slow studies are in
# bench/reissner_beam).
tendril_add_test(test_reissner_beam
  SOURCES beam_fixture.cpp corotational_test.cpp linear_statics_test.cpp large_deflection_test.cpp
          buckling_test.cpp ring_growth_test.cpp element_io_test.cpp static_buckling_test.cpp
          straight_reference_test.cpp
  LIBRARIES reissner_beam_impl Eigen3::Eigen)
# Scenes in the tests load the plugins from the build tree.
foreach(plugin tendril_reissner_beam tendril_static)
  if(TARGET ${plugin})
    add_dependencies(test_reissner_beam ${plugin})
  endif()
endforeach()

# The ring in a rigid sphere through whole scene runs: the elastica on the sphere before first
# contact, and shrinking sphere against growing ring.
tendril_add_test(test_reissner_beam_in_sphere SOURCES ring_in_sphere_test.cpp)
add_dependencies(test_reissner_beam_in_sphere tendril_reissner_beam tendril_static tendril_rigid_cavity)

# Growth by injection: elements inserted between steps through the kernel's layout change.
tendril_add_test(test_reissner_beam_injection SOURCES injection_test.cpp
  LIBRARIES reissner_beam_impl Eigen3::Eigen)
add_dependencies(test_reissner_beam_injection tendril_reissner_beam tendril_static tendril_rigid_cavity tendril_hertz_coulomb tendril_newmark tendril_explicit)
