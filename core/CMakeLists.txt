# The kernel: interfaces, model, assembly, CHOLMOD/UMFPACK solver, registry and loader, scenes.
file(GLOB TENDRIL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tendril_core SHARED ${TENDRIL_CORE_SOURCES})
add_library(tendril::core ALIAS tendril_core)
set_target_properties(tendril_core PROPERTIES OUTPUT_NAME tendril_core EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tendril_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(tendril_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
# OpenMP: only to bound CHOLMOD's own OpenMP teams (src/bounded_openmp_teams.hpp).
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(tendril_core PRIVATE Eigen3::Eigen yaml-cpp muparser::muparser ${CHOLMOD_LIBRARY} ${UMFPACK_LIBRARY}
  ${SUITESPARSECONFIG_LIBRARY} ${CMAKE_DL_LIBS} Threads::Threads OpenMP::OpenMP_CXX)
target_compile_definitions(tendril_core PRIVATE
  TENDRIL_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${TENDRIL_PLUGIN_SUBDIR}"
  TENDRIL_VERSION="${PROJECT_VERSION}")
install(TARGETS tendril_core EXPORT TendrilTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tendril DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
