# The point-contact law shared by the contact plugins (hertz_coulomb between bodies,
# rigid_cavity against rigid walls): Hertz's normal force, the Kelvin–Voigt dashpot and
# Coulomb stick–slip friction with stick anchors. A static library of plain functions: no
# plugin includes another plugin's headers, both link this. body_materials reads the scene and
# the elements (kernel headers only).
add_library(tendril_contact_law STATIC src/hertz.cpp src/kelvin_voigt.cpp src/friction.cpp src/point_contact.cpp
  src/body_materials.cpp src/node_masses.cpp src/section_slip.cpp)
target_include_directories(tendril_contact_law PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tendril_contact_law PUBLIC tendril_core Eigen3::Eigen)
set_target_properties(tendril_contact_law PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
