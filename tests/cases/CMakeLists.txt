# Whole-case tests: tutorials run in-process at test resolution, checked against exact solutions.
shizuku_test(test_cases SOURCES SodTest.cpp CaseErrorsTest.cpp EffectsTest.cpp RestartTest.cpp HeatingCoolingTest.cpp
  ThreadDeterminismTest.cpp ViscositySwitchTest.cpp CullenDehnenSwitchTest.cpp ViscosityForceLoopTest.cpp NeighbourReuseTest.cpp SquareTest.cpp ArtificialConductivityTest.cpp IndividualTimeStepsTest.cpp GracefulStopTest.cpp
  HostileInputTest.cpp
  LIBS Shizuku::simulation Shizuku::init Shizuku::exact sphStudyDict LABELS case)

# The installed binaries: every built-in model is visible (the --as-needed linker trap), and the
# Sod tutorial runs from its Allrun script.
add_test(NAME builtin_models_registered
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_registered.sh $<TARGET_FILE:sphSolve> ${PROJECT_SOURCE_DIR}/libraries)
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
# Every tutorial as a user takes it: copied under another name to another place, ./Allrun -quick
# (a few seconds each), then its main outputs. The plugin tutorial's is in tests/plugins.
function(tutorial_quick NAME DIR)
  add_test(NAME tutorial_quick_${NAME}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial_quick.sh ${CMAKE_BINARY_DIR}/bin
            ${PROJECT_SOURCE_DIR}/tutorials/${DIR} ${CMAKE_BINARY_DIR}/tutorial-runs/quick/${NAME} ${ARGN})
  shizuku_test_properties(tutorial_quick_${NAME} PROPERTIES LABELS tutorial TIMEOUT 180
    PASS_REGULAR_EXPRESSION "tutorial quick ok")
endfunction()
tutorial_quick(sod shockTube/sod quick/VTK/quick.pvd quick/postProcessing/sample/errors.csv py:quick/sod_profiles.png)
# The Sod tables' script (README.md and FORMULATIONS.md) at its quick size: two resolutions, two
# formulations and the regions table of the second.
tutorial_quick(sodStudy shockTube/sod sodStudy.md "line:sodStudy.md:| 900 | 0.00" "line:sodStudy.md:| `{type: disph}` | 0.00"
  "py:line:sodStudy.md:| formulation | P over the contact")
set_tests_properties(tutorial_quick_sodStudy PROPERTIES ENVIRONMENT ALLRUN=Allstudy)
tutorial_quick(stillTank freeSurface/stillTank quick/VTK/quick.pvd py:quick/stillTank.png)
tutorial_quick(damBreak freeSurface/damBreak runs/a20/VTK/a20.pvd py:damBreak.png)
# The elliptical drop at dx = 0.05 and 0.025: Allrun -quick fails when their semi-axes at t = 0.0076 are over 0.5 % off
# the exact ones (measured 0.27 %, 0.17 %) or the error does not fall from the one to the other.
tutorial_quick(ellipticalDrop freeSurface/ellipticalDrop runs/dx0.05/VTK/dx0.05.pvd py:ellipticalDrop.png "py:line:log.ellipticalDrop:semi-axes within 0.5 %"
  "py:line:log.ellipticalDrop:error falls with dx")
# About 20 s of one core (the dx = 0.025 run is 15 s of it): more room than the others' 180 s on a loaded machine.
set_tests_properties(tutorial_quick_ellipticalDrop PROPERTIES TIMEOUT 400)
# damBreak3D's quick run from a copy, with its physics, table and picture: tests/freeSurface.
tutorial_quick(hydrostaticColumn freeSurface/hydrostaticColumn runs/standardSPH/VTK/standardSPH.pvd
  runs/standardSPH-hydrostatic/VTK/standardSPH-hydrostatic.pvd py:column_profiles.png
  "py:line:hydrostaticColumn.md:| standardSPH-hydrostatic | ")
tutorial_quick(twoFluids multiMaterial/twoFluids quick/VTK/quick.pvd py:quick/twoFluids.md)
tutorial_quick(squareTest contact/squareTest runs/disph/VTK/disph.pvd py:runs/squareTest.md py:runs/squareTest_history.png)
tutorial_quick(kelvinHelmholtz instability/kelvinHelmholtz runs/volume_32/VTK/volume_32.pvd py:runs/kelvinHelmholtz.md)
tutorial_quick(studySod studies/accuracyCost/sod quick/study.csv quick/study.md py:quick/study.png)
tutorial_quick(studyGresho studies/accuracyCost/gresho quick/study.csv quick/study.md py:quick/study.png)
tutorial_quick(studySedov studies/accuracyCost/sedov quick/study.csv quick/study.md py:quick/study.png)
tutorial_quick(studySelfGravityTheta studies/selfGravityTheta quick/study.csv quick/study.md py:quick/study.png)
tutorial_quick(individualTimeSteps studies/individualTimeSteps/sedov2D runs/itsLimiter/VTK/itsLimiter.pvd
  py:runs/results.md)
# The n = 1 polytrope under selfGravity: Allrun -quick fails on an energy change over 1 % or a 90 % radius drift over 5 %.
tutorial_quick(polytrope planets/polytrope quick/volume/VTK/volume.pvd quick/disph/VTK/disph.pvd "py:line:quick/polytrope.md:| disph | 2 |")
# The Evrard collapse with every formulation against the 1D reference (2000 particles to t = 1.2,
# the Cullen & Dehnen viscosity switch): Allrun -quick fails on an energy change over 1 %, a
# kinetic-energy peak off the reference's by 0.03 in time or 28 % in value, or thermal or
# potential energy at t = 1.2 off by 13 %.
tutorial_quick(evrard planets/evrard quick/standardSPH/VTK/standardSPH.pvd quick/volume/VTK/volume.pvd
  "py:line:quick/evrard.md:every run: energy change below 1%" py:quick/evrard_energies.png py:quick/evrard_profiles.png
  png:quick/evrard_velocity.png)
# About 1 min of one core (four runs of 2000 particles, the reference, the picture): the 180 s limit
# of the other tutorials is too short for it on a shared machine.
set_tests_properties(tutorial_quick_evrard PROPERTIES TIMEOUT 600)
# The Evrard collapse converges to its 1D reference: standard SPH at 2008, 4032 and 8024 particles
# to t = 2; every error (energies at t = 0.8 and 2, L1 density and radial velocity at t = 0.8)
# falls by a factor below 0.95 per doubling of N (measured 0.63-0.87), and the 8024-particle errors
# at t = 0.8 lie below 25 % (measured at most 19.3 %). About 7 min of one core.
add_test(NAME tutorial_evrard_converges_to_reference
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial_quick.sh ${CMAKE_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/tutorials/planets/evrard ${CMAKE_BINARY_DIR}/tutorial-runs/convergence/evrard
          convergence/N8000/VTK/N8000.pvd "py:line:convergence/evrardConvergence.md:converges: ")
shizuku_test_properties(tutorial_evrard_converges_to_reference PROPERTIES LABELS "case;tutorial" TIMEOUT 1200
  ENVIRONMENT ALLRUN_OPTION=-convergence PASS_REGULAR_EXPRESSION "tutorial quick ok")
# The granite planet (Tillotson, selfGravity): Allrun -quick fails if volume or ydisph stops, a particle escapes, the energy changes by over 1e-3 or r90 drifts by over 3 %.
tutorial_quick(granitePlanet planets/granitePlanet quick/volume/VTK/volume.pvd quick/ydisph/VTK/ydisph.pvd "py:line:quick/granitePlanet.md:| ydisph | 2.04 |")
# The 10:1 granite impact with volume SPH: Allrun -quick fails if the run stops, energy or angular momentum change by over 1e-3, or under 80 % of the mass is bound.
tutorial_quick(impact planets/impact quick/volume/VTK/volume.pvd "py:line:quick/impact.md:| volume | 1500 |" py:quick/impact_volume.png)

# The applications' command lines: help text, plugin hints, the periodic-gravity warning, the
# progress line.
add_test(NAME cli_help_hints_and_progress
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/tutorial-runs/cli)
set_tests_properties(cli_help_hints_and_progress PROPERTIES LABELS case PASS_REGULAR_EXPRESSION "cli ok")

# Every case dictionary declared: -help controlDict (and the others) prints its keys; -validate
# refuses what the run refuses (disph with tait, Adami walls with disph) with the run's message.
add_test(NAME cli_dictionary_help_and_validate
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_dictionary_help.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/tutorial-runs/dictionaryHelp)
set_tests_properties(cli_dictionary_help_and_validate PROPERTIES LABELS case PASS_REGULAR_EXPRESSION "dictionary help ok")

# sphSolve's -threads and OMP_NUM_THREADS: outside 1..limit refused (100000 crashed libgomp, 0 and
# -3 were accepted), more than the cores warned about, the header says "1 thread".
add_test(NAME sphSolve_threads_option
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_threads.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tutorial-runs/threads)
set_tests_properties(sphSolve_threads_option PROPERTIES LABELS "case" PASS_REGULAR_EXPRESSION "threads ok")

# selfGravity: a cold self-gravitating ball collapses with its total energy conserved (the final
# report's), with global and individual time steps; a periodic domain is refused.
add_test(NAME selfGravity_collapse_conserves_energy
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_selfGravity.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/tutorial-runs/selfGravity)
set_tests_properties(selfGravity_collapse_conserves_energy PROPERTIES LABELS case PASS_REGULAR_EXPRESSION "selfGravity ok")
# sphInit's equilibriumBody on the polytrope tutorial's case: the body it reports, and its refusals.
add_test(NAME equilibriumBody_sphInit_builds_and_refuses COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_equilibriumBody.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/tutorials/planets/polytrope ${CMAKE_BINARY_DIR}/tutorial-runs/equilibriumBody)
set_tests_properties(equilibriumBody_sphInit_builds_and_refuses PROPERTIES LABELS case PASS_REGULAR_EXPRESSION "equilibriumBody ok")
