# The vtk observer (the written XML parsed back and compared with the model) and its base64
# encoder against the RFC 4648 vectors.
tendril_add_test(test_vtk SOURCES test_vtk.cpp test_base64.cpp ${PROJECT_SOURCE_DIR}/analyses/vtk/base64.cpp
  LIBRARIES analyses_test_fixture)
target_include_directories(test_vtk PRIVATE ${PROJECT_SOURCE_DIR}/analyses/vtk)
add_dependencies(test_vtk tendril_vtk)
# The contact_points observer's files read back as ParaView does (VTK's reader if the Debian
# python3-vtk9 module is there, else the XML), against the Hertz closed form.
find_program(DEBIAN_PYTHON3_VTK NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3_VTK)
  add_test(NAME ContactPoints.ParaViewReadsTheHertzContact
    COMMAND ${DEBIAN_PYTHON3_VTK} ${CMAKE_CURRENT_SOURCE_DIR}/test_contact_points.py $<TARGET_FILE:tendril>)
endif()
