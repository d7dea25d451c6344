# Boundary conditions of the Loop shell through kernel ties: convergence tables (not run in CI).
add_executable(loop_shell_tie_boundaries tie_boundaries.cpp)
target_include_directories(loop_shell_tie_boundaries PRIVATE ${PROJECT_SOURCE_DIR}/tests/loop_shell)
target_link_libraries(loop_shell_tie_boundaries PRIVATE tendril_core)
add_dependencies(loop_shell_tie_boundaries tendril_loop_shell)
