cmake_minimum_required(VERSION 3.22)
project(tendril VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release is -O2 (not CMake's default -O3): the tuned, tested configuration.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "" FORCE)

option(TENDRIL_BUILD_TESTS "Build the tests" ON)
option(TENDRIL_BUILD_BENCH "Build the benchmarks" ON)

include(GNUInstallDirs)
# Build tree mirrors the install tree, so the executable finds its plugins the same way in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(TENDRIL_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/tendril/plugins)
set(TENDRIL_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${TENDRIL_PLUGIN_SUBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")
# The build tree mirrors the install tree, so it uses the install RPATH as it is. Otherwise CMake
# pads the build RPATH with empty entries (":::") to make room for the install one, and the
# dynamic loader reads an empty entry as the current directory: a libcholmod.so.3 in the cwd
# would be loaded. tests/cli checks the binaries, scripts/check-sdk the installed copies.
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(muparser REQUIRED)  # scene parameter expressions
find_package(Threads REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)

include(cmake/TendrilPlugin.cmake)

add_subdirectory(core)
add_subdirectory(cli)

# Plugin folders: every subfolder with a CMakeLists.txt is a plugin (no list to keep in sync).
foreach(group elements contact plugins integrators analyses)
  file(GLOB children RELATIVE ${PROJECT_SOURCE_DIR}/${group} ${PROJECT_SOURCE_DIR}/${group}/*/CMakeLists.txt)
  list(SORT children)
  foreach(child ${children})
    get_filename_component(dir ${child} DIRECTORY)
    add_subdirectory(${group}/${dir})
  endforeach()
endforeach()

add_subdirectory(repro)

if(TENDRIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TENDRIL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installable SDK: kernel library, headers, the plugin CMake function, a CMake package.
include(CMakePackageConfigHelpers)
install(EXPORT TendrilTargets NAMESPACE tendril:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tendril)
configure_package_config_file(cmake/tendrilConfig.cmake.in ${PROJECT_BINARY_DIR}/tendrilConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tendril PATH_VARS TENDRIL_PLUGIN_SUBDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tendrilConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tendrilConfig.cmake ${PROJECT_BINARY_DIR}/tendrilConfigVersion.cmake
  cmake/TendrilPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tendril)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tendril/scenes OPTIONAL)
