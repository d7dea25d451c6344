# Candidate search (BVH build, refit, pair query) and narrow phase of the hertz_coulomb contact
# against the naive all-pairs search, on a filament packed against the inside of a sphere sheet,
# 10^3 ... 10^5 primitives. Writes a CSV; not run in CI.
add_executable(bench_contact_search contact_search.cpp)
target_link_libraries(bench_contact_search PRIVATE hertz_coulomb_impl Eigen3::Eigen)

# Search + narrow phase against one Newton iteration (assembly, factorization, solve) of the same
# model at the paper's size (loads the plugins from the build tree).
add_executable(bench_contact_vs_newton contact_vs_newton.cpp spiral_packing.cpp refit_query.cpp)
target_link_libraries(bench_contact_vs_newton PRIVATE tendril_core tendril_dynamics_common hertz_coulomb_impl Eigen3::Eigen)
# It loads these plugins at run time: build them with it.
add_dependencies(bench_contact_vs_newton tendril_reissner_beam tendril_loop_shell tendril_hertz_coulomb tendril_static)
