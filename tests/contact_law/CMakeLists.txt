# Unit tests of the shared point-contact law (contact/law): closed forms and finite differences.
tendril_add_test(test_contact_law SOURCES point_contact_test.cpp friction_history_test.cpp section_slip_test.cpp
  LIBRARIES tendril_contact_law Eigen3::Eigen)
