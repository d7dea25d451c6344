# `tendril sweep` (cli/sweep): the local pool, resuming, shards and the table (test_sweep.py),
# and the same sweep submitted to a real single-node Slurm (slurm_test.sh; skipped when Slurm
# and munge are not installed or the tests do not run as root); the sweep files of repro/sweeps
# list their runs, and each run's scene checks (test_repro_sweeps.py).
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME Sweep.LocalPoolResumeShardsAndTable
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  set_tests_properties(Sweep.LocalPoolResumeShardsAndTable PROPERTIES TIMEOUT 600)
  add_test(NAME Sweep.SlurmArrayGathersTheLocalTable
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  set_tests_properties(Sweep.SlurmArrayGathersTheLocalTable PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  add_test(NAME Sweep.ReproSweepFilesListRunsWhoseScenesCheck
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_repro_sweeps.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
            ${PROJECT_SOURCE_DIR}/repro/sweeps)
endif()
