# Order parameters as plain functions (a static library the tests link directly) and the
# `order_parameters` observer plugin around them.
add_library(tendril_order_parameter_math STATIC curve.cpp turning_disorder.cpp chirality.cpp winding_and_loops.cpp
  far_distance.cpp coil_inclination.cpp torsion.cpp phase.cpp)
target_include_directories(tendril_order_parameter_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tendril_order_parameter_math PRIVATE Eigen3::Eigen)
set_target_properties(tendril_order_parameter_math PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
tendril_add_plugin(order_parameters SOURCES order_parameters_plugin.cpp order_parameters_observer.cpp
  LIBRARIES tendril_order_parameter_math TYPES "observer order_parameters")
