# Unit tests of the hertz_coulomb contact geometry and laws (closed forms, brute force and
# finite differences; no timings — those are in bench/contact).
tendril_add_test(test_hertz_coulomb
  SOURCES segment_distance_test.cpp point_triangle_test.cpp distance_derivatives_test.cpp
          hertz_test.cpp kelvin_voigt_test.cpp friction_test.cpp pair_contact_test.cpp bvh_test.cpp candidate_search_test.cpp contact_area_test.cpp ccd_test.cpp step_admissibility_test.cpp
          segment_remap_test.cpp capsule_line_test.cpp capsule_pair_test.cpp sheet_pair_test.cpp deep_barrier_test.cpp
          crossing_guard_test.cpp
  LIBRARIES hertz_coulomb_impl Eigen3::Eigen)

# The plugin in scene runs (loads the plugins from the build tree).
tendril_add_test(test_hertz_coulomb_scenes SOURCES crossed_beams_scene_test.cpp resume_scene_test.cpp body_material_scene_test.cpp
  tunnelling_scene_test.cpp rings_scene_test.cpp ring_self_contact_test.cpp thick_sheet_scene_test.cpp
  injection_contact_scene_test.cpp energy_balance_scene_test.cpp growth_push_scene_test.cpp
  adaptive_skin_scene_test.cpp)
foreach(plugin tendril_hertz_coulomb tendril_reissner_beam tendril_loop_shell tendril_rigid_cavity tendril_static tendril_newmark tendril_explicit tendril_dynamics)
  if(TARGET ${plugin})
    add_dependencies(test_hertz_coulomb_scenes ${plugin})
  endif()
endforeach()
