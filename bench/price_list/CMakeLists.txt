# Price list: wall time against three errors (first-contact length l*, U_b at a fixed l, the
# shape at l*) of the ring growing in a rigid sphere, over filament elements and integrator
# settings. Not run in CI; bench/price_list/price_list.sh makes the CSV and the picture.
add_executable(bench_price_list price_list.cpp)
target_link_libraries(bench_price_list PRIVATE tendril_core Eigen3::Eigen)
# The growth run is the one tests/newmark measures (tests/newmark/growth_contact.hpp), its
# contact test tests/reissner_beam/self_contact.hpp.
target_include_directories(bench_price_list PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/newmark
                                                    ${PROJECT_SOURCE_DIR}/tests/reissner_beam)
add_dependencies(bench_price_list tendril_newmark tendril_static tendril_reissner_beam tendril_rigid_cavity)
