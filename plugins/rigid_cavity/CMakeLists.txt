# The rigid wall (sphere or plane) with the shared point-contact law of contact/law.
tendril_add_plugin(rigid_cavity
  SOURCES rigid_cavity.cpp wall_shapes.cpp rigid_cavity_plugin.cpp
  TYPES "interaction rigid_cavity"
  LIBRARIES tendril_contact_law Eigen3::Eigen)
