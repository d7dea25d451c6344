# The Reissner beam element plugin. The element code is a static library too, so the unit
# tests can call the element's kinematics directly.
add_library(reissner_beam_impl STATIC corotational.cpp reference_triads.cpp reissner_beam_element.cpp injection.cpp)
target_include_directories(reissner_beam_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reissner_beam_impl PUBLIC Eigen3::Eigen PRIVATE tendril_core)
# Large bodies are assembled by several threads (colour by colour); without OpenMP the
# pragma is ignored and the loop runs serially.
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(reissner_beam_impl PUBLIC OpenMP::OpenMP_CXX)
endif()
set_target_properties(reissner_beam_impl PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

tendril_add_plugin(reissner_beam
  SOURCES reissner_beam_plugin.cpp
  TYPES "element reissner_beam"
  LIBRARIES reissner_beam_impl Eigen3::Eigen)
