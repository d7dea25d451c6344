# Truss element tests: the bar's mechanics alone, and truss scenes through the kernel.
tendril_add_test(truss_bar_test SOURCES bar_test.cpp LIBRARIES Eigen3::Eigen)
target_include_directories(truss_bar_test PRIVATE ${PROJECT_SOURCE_DIR}/elements/truss)

tendril_add_test(truss_scene_test SOURCES truss_scene_test.cpp)
target_include_directories(truss_scene_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/static)
add_dependencies(truss_scene_test tendril_truss tendril_static)

tendril_add_test(truss_samples_test SOURCES truss_samples_test.cpp)
add_dependencies(truss_samples_test tendril_truss)
