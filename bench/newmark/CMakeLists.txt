# Work-precision study of the dynamic integrators on a large-rotation beam problem (a
# flexible pendulum). Not run in CI: `bench_newmark_work_precision <output folder>`.
add_executable(bench_newmark_work_precision work_precision.cpp)
target_link_libraries(bench_newmark_work_precision PRIVATE tendril_core)
add_dependencies(bench_newmark_work_precision tendril_newmark tendril_explicit tendril_reissner_beam)
