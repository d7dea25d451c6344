# The truss element plugin: libtendril_truss.so and its manifest tendril_truss.types.
tendril_add_plugin(truss
  SOURCES truss_plugin.cpp truss_element.cpp
  TYPES "element truss"
  LIBRARIES Eigen3::Eigen)
