# The tendril command line, run as a separate process: exit codes, messages, plugin listing,
# and a tiny static run with --out and --set.
# test_cli_robust: what a careless or hostile scene meets (issue classes: unreachable
# selections, integer ranges, hangs, factory errors, resource bounds, output confinement,
# stop outcomes, resumed histories, RUNPATH, plugin folder permissions).
# test_cli_robust_runs: runs that must end clearly (singular systems, non-finite increments,
# explicit steps at t_end, SIGKILL and periodic checkpoints).
# test_cli_capstan: wall friction on a curved wall against the capstan equation.
# test_cli_newton_floor: Newton stops at the residual's round-off floor of a long stiff filament.
foreach(t test_cli test_cli_robust test_cli_robust_runs test_cli_capstan test_cli_newton_floor)
  tendril_add_test(${t} SOURCES ${t}.cpp)
  target_compile_definitions(${t} PRIVATE
    TENDRIL_EXE="$<TARGET_FILE:tendril>"
    TENDRIL_CORE_LIB="$<TARGET_FILE:tendril_core>"
    TENDRIL_PLUGIN_DIR="${TENDRIL_PLUGIN_OUTPUT_DIR}"
    TENDRIL_TEST_PLUGIN_ROOT="${CMAKE_BINARY_DIR}/test_plugins"
    TENDRIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${t} tendril)
endforeach()
# `tendril plugins` loads every plugin of the build tree, so all of them must be built.
foreach(group elements contact plugins integrators analyses)
  file(GLOB children RELATIVE ${PROJECT_SOURCE_DIR}/${group} ${PROJECT_SOURCE_DIR}/${group}/*/CMakeLists.txt)
  foreach(child ${children})
    get_filename_component(dir ${child} DIRECTORY)
    if(TARGET tendril_${dir})
      add_dependencies(test_cli tendril_${dir})
      add_dependencies(test_cli_robust tendril_${dir})
      add_dependencies(test_cli_robust_runs tendril_${dir})
      add_dependencies(test_cli_capstan tendril_${dir})
      add_dependencies(test_cli_newton_floor tendril_${dir})
    endif()
  endforeach()
endforeach()
