find_package(benchmark REQUIRED)
# Every subfolder with a CMakeLists.txt holds one benchmark or study program.
file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT children)
foreach(child ${children})
  get_filename_component(dir ${child} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
