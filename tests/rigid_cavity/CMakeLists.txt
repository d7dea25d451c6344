tendril_add_test(test_rigid_cavity SOURCES rigid_cavity_test.cpp)
add_dependencies(test_rigid_cavity tendril_rigid_cavity tendril_reissner_beam tendril_loop_shell tendril_static)
# The wall law (Hertz, Kelvin–Voigt, Coulomb) in scene runs against closed forms.
tendril_add_test(test_rigid_wall_scenes SOURCES wall_law_scenes_test.cpp rolling_scenes_test.cpp LIBRARIES Eigen3::Eigen)
add_dependencies(test_rigid_wall_scenes tendril_rigid_cavity tendril_reissner_beam tendril_truss tendril_static tendril_newmark)
if(TARGET tendril_dynamics)
  add_dependencies(test_rigid_wall_scenes tendril_dynamics)
endif()
