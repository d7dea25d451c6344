# Loop shell timing and accuracy studies (not run in CI).
add_executable(loop_shell_sphere_newton sphere_newton.cpp)
target_link_libraries(loop_shell_sphere_newton PRIVATE tendril_core)
add_dependencies(loop_shell_sphere_newton tendril_loop_shell)

add_executable(loop_shell_scordelis_lo scordelis_lo.cpp)
target_include_directories(loop_shell_scordelis_lo PRIVATE ${PROJECT_SOURCE_DIR}/tests/loop_shell)
target_link_libraries(loop_shell_scordelis_lo PRIVATE tendril_core)
add_dependencies(loop_shell_scordelis_lo tendril_loop_shell)
