# bench_solver: CHOLMOD (tendril::LinearSolver) vs Eigen SimplicialLDLT on a ~50k-unknown
# solid-mesh-like SPD matrix. Also calls cholmod_analyze directly to time the analysis alone.
add_executable(bench_solver bench_solver.cpp)
target_include_directories(bench_solver PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(bench_solver PRIVATE tendril_core benchmark::benchmark Eigen3::Eigen
  ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
