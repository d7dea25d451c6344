# `tendril repro CASE` (repro/README.md): the paper's results rerun, one command each. The script
# is copied into bin/ as tendril-repro with the source tree's scenes folder and cases' modules
# (tendril_repro/) written in; the installed copy finds share/tendril/scenes and
# share/tendril/repro beside its bin/ instead.
set(TENDRIL_SOURCE_SCENES ${PROJECT_SOURCE_DIR}/scenes)
set(TENDRIL_SOURCE_REPRO ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(tendril-repro.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/tendril-repro @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(TENDRIL_SOURCE_SCENES "")
set(TENDRIL_SOURCE_REPRO "")
configure_file(tendril-repro.py ${CMAKE_CURRENT_BINARY_DIR}/tendril-repro.installed @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/tendril-repro.installed DESTINATION ${CMAKE_INSTALL_BINDIR}
  RENAME tendril-repro)
install(DIRECTORY tendril_repro DESTINATION ${CMAKE_INSTALL_DATADIR}/tendril/repro
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
