find_package(GTest REQUIRED)
include(GoogleTest)

# The fast unit tests of the kernel, the observers and the truss (ctest label "unit", ninja
# target unit_tests): what scripts/test also runs under ASan + UBSan.
set(TENDRIL_UNIT_TESTS test_core test_core_linalg core_ties_test test_analyses truss_bar_test truss_scene_test
    static_settings_test newmark_gmres_test)

# tendril_add_test(<name> SOURCES ... [LIBRARIES ...]): one gtest executable, tests discovered.
function(tendril_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE tendril_core GTest::gtest_main ${T_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)  # tendril_test/*.hpp
  set(labels "")
  if(name IN_LIST TENDRIL_UNIT_TESTS)
    set(labels unit)
  endif()
  # PRE_TEST: the case list follows the plugins present when ctest runs (conformance samples of a
  # plugin rebuilt after the test program are not missed).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 600 LABELS "${labels}")
endfunction()

# Every subfolder with a CMakeLists.txt holds tests (tests/core, tests/conformance, tests/<plugin>).
file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT children)
foreach(child ${children})
  get_filename_component(dir ${child} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

add_custom_target(unit_tests)
foreach(t ${TENDRIL_UNIT_TESTS})
  if(TARGET ${t})
    add_dependencies(unit_tests ${t})
  endif()
endforeach()
