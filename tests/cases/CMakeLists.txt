# Whole-case tests: tutorials run in-process at test resolution, checked against exact solutions.
shizuku_test(test_cases SOURCES SodTest.cpp CaseErrorsTest.cpp EffectsTest.cpp RestartTest.cpp HeatingCoolingTest.cpp
  ThreadDeterminismTest.cpp ViscositySwitchTest.cpp SquareTest.cpp IndividualTimeStepsTest.cpp
  LIBS Shizuku::simulation Shizuku::init Shizuku::exact LABELS case)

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

# Confinement to the case directory, the per-case lock and sphStudy's points, with the built
# binaries (check_confinement.sh: one scenario per bug it covers).
foreach(scenario symlinked_VTK_and_checkpoint_dirs_refused initialParticles_outside_the_case_refused planted_crash_dump_symlinks_targets_untouched second_writer_on_a_case_refused_with_the_pid sphStudy_quote_label_dotdot_label_and_dotdot_set_key_refused
    sphInit_and_sphSample_paths_outside_refused)
  add_test(NAME confinement_${scenario}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_confinement.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/confinement-runs ${scenario})
  set_tests_properties(confinement_${scenario} PROPERTIES LABELS "case" PASS_REGULAR_EXPRESSION "${scenario} ok")
endforeach()

# The restart contract under 12 random SIGKILLs: series, outputs and final state as one run's.
add_test(NAME restart_kill_chain_matches_uninterrupted_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_kill_chain.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/restart-runs)
set_tests_properties(restart_kill_chain_matches_uninterrupted_run PROPERTIES LABELS "case" PASS_REGULAR_EXPRESSION "kill chain ok")
