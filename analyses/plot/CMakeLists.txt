# `tendril plot OUTDIR` (Python scripts: Debian's python3-matplotlib for the plots, python3-vtk9
# under xvfb-run for the snapshot): copied into bin/ as tendril-plot and tendril-snapshot beside
# tendril and tendril-reference, which tendril-plot calls for the analytic curves.
set(plot_scripts)
foreach(name tendril-plot tendril-snapshot)
  set(script ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name})
  add_custom_command(OUTPUT ${script}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py ${script}
    COMMAND chmod +x ${script}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py VERBATIM)
  list(APPEND plot_scripts ${script})
  install(PROGRAMS ${name}.py DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME ${name})
endforeach()
add_custom_target(tendril-plot ALL DEPENDS ${plot_scripts})
add_dependencies(tendril-plot tendril-reference)
