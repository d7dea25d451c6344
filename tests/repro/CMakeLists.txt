# `tendril repro` (repro/): every case at its quick size through the CLI (test_repro.py).
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME Repro.QuickCasesReproduceThePaper
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_repro.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  set_tests_properties(Repro.QuickCasesReproduceThePaper PROPERTIES TIMEOUT 1800)
  # The folded cascade's analysis on a synthetic run with closed-form answers (its runs take an
  # hour at full size and a quarter of one at the quick size: repro/README.md).
  add_test(NAME Repro.FoldedCascadeAnalysis
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_folded_cascade_analysis.py ${PROJECT_SOURCE_DIR}/repro)
  # The phase diagram's analysis on synthetic sweep tables with a known boundary (its sweep takes
  # hours: repro/README.md).
  add_test(NAME Repro.PhaseDiagramAnalysis
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_phase_diagram_analysis.py ${PROJECT_SOURCE_DIR}/repro)
  # Fig. 5's lower half, the same on synthetic tables over epsilon x mu (its runs are on a level-4
  # sheet, hours each).
  add_test(NAME Repro.PhaseDiagramFrictionAnalysis
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_phase_diagram_friction_analysis.py ${PROJECT_SOURCE_DIR}/repro)
  # A case's run stopped by SIGINT continues on the rerun (a real Newmark run, ~30 s).
  add_test(NAME Repro.RunsContinueWhereTheyStopped
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_runner_resume.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
            ${PROJECT_SOURCE_DIR}/repro ${PROJECT_SOURCE_DIR}/scenes)
  set_tests_properties(Repro.RunsContinueWhereTheyStopped PROPERTIES TIMEOUT 600)
  # Two cases share a simulation: a finished sweep run of the same physics is copied in (no run).
  add_test(NAME Repro.CasesShareARunOfTheSamePhysics
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_runner_adopt.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
            ${PROJECT_SOURCE_DIR}/repro ${PROJECT_SOURCE_DIR}/scenes)
  # The slower cases (Newmark runs past first self-contact): one test per case, so they run in
  # parallel.
  foreach(case polar_field injection_vs_uniform bending_energy disorder_friction converse)
    add_test(NAME Repro.${case}
      COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_repro.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${case})
    set_tests_properties(Repro.${case} PROPERTIES TIMEOUT 1800)
  endforeach()
endif()
