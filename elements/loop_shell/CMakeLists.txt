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
  quadrature.cpp
  tangent_dispatch.cpp)
target_include_directories(loop_shell_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(loop_shell_math PUBLIC Eigen3::Eigen)

# The element tangent contraction (tangent_kernel.hpp), plain loops left to the vectorizer
# (-O3 for this file), compiled for generic x86-64 and, where the compiler can, for
# x86-64-v3 (AVX2 + FMA); tangent_dispatch.cpp picks one from the CPU at run time.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=x86-64-v3 TENDRIL_HAVE_X86_64_V3)
function(loop_shell_tangent_variant name)
  add_library(loop_shell_tangent_${name} OBJECT tangent_kernel.cpp)
  target_compile_definitions(loop_shell_tangent_${name} PRIVATE TANGENT_KERNEL_NS=tangent_${name})
  target_compile_options(loop_shell_tangent_${name} PRIVATE -O3 -fno-tree-loop-distribute-patterns ${ARGN})
  target_sources(loop_shell_math PRIVATE $<TARGET_OBJECTS:loop_shell_tangent_${name}>)
endfunction()
loop_shell_tangent_variant(generic)
if(TENDRIL_HAVE_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  loop_shell_tangent_variant(x86_64_v3 -march=x86-64-v3)
  # PUBLIC: the tests check both variants.
  target_compile_definitions(loop_shell_math PUBLIC TENDRIL_TANGENT_X86_64_V3)
endif()

tendril_add_plugin(loop_shell
  SOURCES loop_shell_plugin.cpp loop_shell_element.cpp parallel_split.cpp
  TYPES "element loop_shell" "mesh_generator icosphere" "mesh_generator rectangle"
        "mesh_generator cylinder_patch" "mesh_generator obj_triangles"
  LIBRARIES loop_shell_math OpenMP::OpenMP_CXX)
set_source_files_properties(loop_shell_element.cpp kirchhoff_love.cpp PROPERTIES COMPILE_OPTIONS -O3)
