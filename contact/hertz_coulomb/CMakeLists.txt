# The hertz_coulomb contact plugin: Hertz–Kelvin–Voigt normal law and Coulomb stick–slip
# friction between capsules (beam centre lines with a radius) and sheet triangles (middle
# surface with a thickness). The geometry is a static library, so the unit tests call it
# directly; the point laws (Hertz, Kelvin–Voigt, Coulomb) are the shared contact/law.
add_library(hertz_coulomb_impl STATIC
  segment_distance.cpp point_triangle.cpp primitive_distance.cpp distance_derivatives.cpp
  hertz.cpp deep_barrier.cpp contact_energy.cpp pair_contact.cpp
  bvh.cpp self_exclusion.cpp candidate_search.cpp contact_area.cpp ccd.cpp step_admissibility.cpp
  segment_remap.cpp capsule_line.cpp capsule_pair.cpp sheet_pair.cpp crossing_guard.cpp lag_record.cpp)
target_include_directories(hertz_coulomb_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hertz_coulomb_impl PUBLIC tendril_contact_law Eigen3::Eigen)
set_target_properties(hertz_coulomb_impl PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

tendril_add_plugin(hertz_coulomb
  SOURCES hertz_coulomb_model.cpp hertz_coulomb_plugin.cpp conformance_samples.cpp
  TYPES "interaction hertz_coulomb"
  LIBRARIES hertz_coulomb_impl Eigen3::Eigen)
