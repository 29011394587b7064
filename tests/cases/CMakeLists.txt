# Whole-case tests: tutorials run in-process at test resolution, checked against exact solutions.
shizuku_test(test_cases SOURCES SodTest.cpp CaseErrorsTest.cpp EffectsTest.cpp RestartTest.cpp HeatingCoolingTest.cpp
  ThreadDeterminismTest.cpp ViscositySwitchTest.cpp SquareTest.cpp IndividualTimeStepsTest.cpp HostileInputTest.cpp
  LIBS Shizuku::simulation Shizuku::init Shizuku::exact sphStudyDict LABELS case)

# The installed binaries: every built-in model is visible (the --as-needed linker trap), and the
# Sod tutorial runs from its Allrun script.
add_test(NAME builtin_models_registered
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_registered.sh $<TARGET_FILE:sphSolve>)
set_tests_properties(builtin_models_registered PROPERTIES LABELS "case")

# The Sod tutorial as a user runs it: its Allrun script with the built binaries on PATH, in a
# scratch copy. Its output feeds the ParaView test (tests/paraview).
set(SOD_RUN_DIR ${CMAKE_BINARY_DIR}/tutorial-runs/sod)
add_test(NAME tutorial_sod_allrun
  COMMAND bash -c "rm -rf '${SOD_RUN_DIR}' && mkdir -p '${SOD_RUN_DIR}' && cp -r '${PROJECT_SOURCE_DIR}/tutorials/shockTube/sod/.' '${SOD_RUN_DIR}' && cd '${SOD_RUN_DIR}' && ./Allclean && PATH='${CMAKE_BINARY_DIR}/bin':$PATH ./Allrun")
set_tests_properties(tutorial_sod_allrun PROPERTIES LABELS "case;tutorial" FIXTURES_SETUP sodOutput
  PASS_REGULAR_EXPRESSION "Open in ParaView: .*/VTK/sod.pvd")

# sphStudy: a 2-point sweep runs, errors fall with resolution, and a second call resumes.
add_test(NAME study_sod_two_points
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_study.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tutorial-runs/study)
set_tests_properties(study_sod_two_points PROPERTIES LABELS "case" PASS_REGULAR_EXPRESSION "study ok")

# sphSolve's -threads and OMP_NUM_THREADS: outside 1..limit refused (100000 crashed libgomp, 0 and
# -3 were accepted), more than the cores warned about, the header says "1 thread".
add_test(NAME sphSolve_threads_option
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_threads.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tutorial-runs/threads)
set_tests_properties(sphSolve_threads_option PROPERTIES LABELS "case" PASS_REGULAR_EXPRESSION "threads ok")
