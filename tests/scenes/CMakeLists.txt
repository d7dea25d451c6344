# Regression runs of the shipped scenes.
tendril_add_test(test_scenes SOURCES default_scene_test.cpp shipped_scenes_test.cpp)
target_compile_definitions(test_scenes PRIVATE TENDRIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_scenes tendril_reissner_beam tendril_truss tendril_loop_shell tendril_rigid_cavity tendril_static
  tendril_energy tendril_probe tendril_quantities tendril_vtk tendril_summary)
# The shipped scenes need these plugins too to validate (the sheet, contact, Newmark, polar field).
foreach(plugin tendril_hertz_coulomb tendril_newmark tendril_dynamics tendril_polar_field)
  if(TARGET ${plugin})
    add_dependencies(test_scenes ${plugin})
  endif()
endforeach()

# Short runs of the ring-in-sheet, shrinking-sheet and paper template scenes (sheet_scenes_test.cpp).
tendril_add_test(test_sheet_scenes SOURCES sheet_scenes_test.cpp)
target_compile_definitions(test_sheet_scenes PRIVATE TENDRIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_sheet_scenes tendril_reissner_beam tendril_loop_shell tendril_static tendril_energy
  tendril_quantities tendril_vtk tendril_summary)
foreach(plugin tendril_hertz_coulomb tendril_newmark tendril_dynamics tendril_polar_field)
  if(TARGET ${plugin})
    add_dependencies(test_sheet_scenes ${plugin})
  endif()
endforeach()

# `tendril check` accepts every scene that ships (exit status 0): a new scene is checked without
# being listed here.
file(GLOB shipped_scenes RELATIVE ${PROJECT_SOURCE_DIR}/scenes CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/scenes/*.yaml ${PROJECT_SOURCE_DIR}/scenes/paper/*.yaml)
foreach(file ${shipped_scenes})
  string(REGEX REPLACE "\\.yaml$" "" scene ${file})
  string(REPLACE "/" "_" test_name "check_${scene}")
  add_test(NAME scenes.${test_name} COMMAND tendril check ${PROJECT_SOURCE_DIR}/scenes/${file})
endforeach()
