add_executable(tendril main.cpp)
target_link_libraries(tendril PRIVATE tendril_core)
target_compile_definitions(tendril PRIVATE TENDRIL_CLI_VERSION="${PROJECT_VERSION}")
install(TARGETS tendril RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
