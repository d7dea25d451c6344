# `tendril repro` (repro/): every case at its quick size through the CLI (test_repro.py).
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME Repro.QuickCasesReproduceThePaper
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_repro.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  set_tests_properties(Repro.QuickCasesReproduceThePaper PROPERTIES TIMEOUT 1800)
endif()
