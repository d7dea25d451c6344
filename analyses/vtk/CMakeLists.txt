tendril_add_plugin(vtk SOURCES vtk_plugin.cpp vtk_observer.cpp contact_points_observer.cpp vtu_writer.cpp pvd_writer.cpp base64.cpp
  TYPES "observer vtk" "observer contact_points")
