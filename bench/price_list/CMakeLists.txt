# Price list: wall time against the error in the first-contact length l* of the ring growing in
# a rigid sphere, over filament elements and the time-step tolerance. Not run in CI:
#   bench_price_list [output folder] [repetitions]
add_executable(bench_price_list price_list.cpp)
target_link_libraries(bench_price_list PRIVATE tendril_core)
# The growth run is the one tests/newmark measures (tests/newmark/growth_contact.hpp).
target_include_directories(bench_price_list PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/newmark)
add_dependencies(bench_price_list tendril_newmark tendril_static tendril_reissner_beam tendril_rigid_cavity)
