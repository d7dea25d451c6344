# The tendril command line, run as a separate process: exit codes, messages, plugin listing,
# and a tiny static run with --out and --set.
tendril_add_test(test_cli SOURCES test_cli.cpp)
target_compile_definitions(test_cli PRIVATE
  TENDRIL_EXE="$<TARGET_FILE:tendril>"
  TENDRIL_TEST_PLUGIN_ROOT="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(test_cli tendril)
# `tendril plugins` loads every plugin of the build tree, so all of them must be built.
foreach(group elements contact plugins integrators analyses)
  file(GLOB children RELATIVE ${PROJECT_SOURCE_DIR}/${group} ${PROJECT_SOURCE_DIR}/${group}/*/CMakeLists.txt)
  foreach(child ${children})
    get_filename_component(dir ${child} DIRECTORY)
    if(TARGET tendril_${dir})
      add_dependencies(test_cli tendril_${dir})
    endif()
  endforeach()
endforeach()
