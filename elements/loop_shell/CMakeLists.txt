# Loop subdivision shell element (Kirchhoff-Love, Cirak, Ortiz & Schröder 2000).
# The geometry and energy kernels form a static library without kernel dependencies, so the
# tests can exercise them directly; the plugin adds the Element, meshes and registration.
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(loop_shell_math STATIC
  loop_basis.cpp
  subdivision_surface.cpp
  boundary_ghosts.cpp
  limit_mask.cpp
  growth.cpp
  kirchhoff_love.cpp
  meshes.cpp
  quadrature.cpp)
target_include_directories(loop_shell_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(loop_shell_math PUBLIC Eigen3::Eigen)

tendril_add_plugin(loop_shell
  SOURCES loop_shell_plugin.cpp loop_shell_element.cpp
  TYPES "element loop_shell" "mesh_generator icosphere" "mesh_generator rectangle"
        "mesh_generator cylinder_patch" "mesh_generator obj_triangles"
  LIBRARIES loop_shell_math OpenMP::OpenMP_CXX)
