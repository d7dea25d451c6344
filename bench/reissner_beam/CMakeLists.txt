# The paper's filament ring at full size (4000 elements of 1 mm, r = 0.5 mm, E = 1 GPa):
# assembly cost per element, one Newton iteration (assembly + CHOLMOD factor + solve), and a
# Newton study with the residual history. Not run in CI.
add_executable(bench_reissner_beam_ring bench_ring.cpp)
target_link_libraries(bench_reissner_beam_ring PRIVATE tendril_core reissner_beam_impl benchmark::benchmark Eigen3::Eigen)
