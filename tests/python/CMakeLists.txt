# The Python reader (python/shizuku) as a user installs it: `pip install --no-build-isolation`
# into a scratch venv, without network, then read the Sod tutorial's output (fixture sodOutput,
# tests/cases) and compared with what the C++ side wrote. Debian's python3 (numpy, setuptools,
# venv from install-dependencies.sh), not whatever python3 comes first on PATH.
find_program(SHIZUKU_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
             DOC "Debian's python3, with python3-numpy, python3-venv and python3-setuptools")
add_test(NAME python_reader_sod
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_reader.sh ${SHIZUKU_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/python
          ${CMAKE_CURRENT_BINARY_DIR}/scratch ${CMAKE_BINARY_DIR}/tutorial-runs/sod)
shizuku_test_properties(python_reader_sod PROPERTIES LABELS "case;python" FIXTURES_REQUIRED sodOutput TIMEOUT 120
  PASS_REGULAR_EXPRESSION "reader ok")

# The reader's error for a file that is not a checkpoint, and for a cut-off one.
add_test(NAME python_reader_bad_checkpoint
  COMMAND ${SHIZUKU_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_checkpoint.py ${PROJECT_SOURCE_DIR}/python
          ${CMAKE_CURRENT_BINARY_DIR}/bad-checkpoint ${CMAKE_BINARY_DIR}/tutorial-runs/sod/checkpoint/latest.chk)
set_tests_properties(python_reader_bad_checkpoint PROPERTIES LABELS "case;python" FIXTURES_REQUIRED sodOutput
  PASS_REGULAR_EXPRESSION "bad checkpoints refused")

# readSolverLog on a finished and a stopped sphSolve log.
add_test(NAME python_reader_solver_log
  COMMAND ${SHIZUKU_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_solver_log.py ${PROJECT_SOURCE_DIR}/python
          ${CMAKE_CURRENT_BINARY_DIR}/solver-log)
set_tests_properties(python_reader_solver_log PROPERTIES LABELS "python" PASS_REGULAR_EXPRESSION "solver log ok")

# The Evrard tutorial's 1D reference with a coarsened envelope (tutorials/planets/evrard).
add_test(NAME evrard_reference_envelope
  COMMAND ${SHIZUKU_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_evrard_reference.py
          ${PROJECT_SOURCE_DIR}/tutorials/planets/evrard)
set_tests_properties(evrard_reference_envelope PROPERTIES LABELS "python" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "evrard reference ok")
