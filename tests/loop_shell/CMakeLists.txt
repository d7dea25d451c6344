# Loop shell: the geometry and energy kernels alone, and shell models through the kernel.
tendril_add_test(loop_shell_math_test
  SOURCES test_basis.cpp test_kirchhoff_love.cpp
  LIBRARIES loop_shell_math)

tendril_add_test(loop_shell_model_test
  SOURCES test_sphere.cpp test_plate.cpp test_element_io.cpp test_scene.cpp test_ring.cpp
          test_linear_benchmarks.cpp test_growth.cpp)
add_dependencies(loop_shell_model_test tendril_static tendril_vtk tendril_quantities)
add_dependencies(loop_shell_model_test tendril_loop_shell)

# Symmetry planes and exact clamps through kernel ties (mirror ties on explicit ghost rows).
tendril_add_test(loop_shell_ties_test SOURCES test_ties.cpp LIBRARIES loop_shell_math)
add_dependencies(loop_shell_ties_test tendril_loop_shell)
