shizuku_test(test_exact
  SOURCES RiemannSolverTest.cpp RiemannWavesTest.cpp RiemannExactTest.cpp ErrorNormsTest.cpp
    SedovTest.cpp GreshoHydrostaticTest.cpp PolytropeTest.cpp
  LIBS Shizuku::exact)

# sphSample against the Gresho and hydrostatic-column solutions (radial and depth profiles), on
# initial particles presented as output: errors vanish where they must and not where they must not.
add_test(NAME sample_exact_solutions
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_sample_exact.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/tutorial-runs/sampleExact)
set_tests_properties(sample_exact_solutions PROPERTIES LABELS "case" PASS_REGULAR_EXPRESSION "sample exact ok")

# The Gresho study's case at 16^2 and 32^2 to t = 0.25: L1(v_phi) below 0.16 (half the mean
# |v_phi| within r = 0.5; measured 0.131 at 32^2, 0.151 at 16^2) and falling with resolution.
add_test(NAME study_gresho_tiny
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_gresho_study.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/tutorial-runs/studyGresho 0.16)
set_tests_properties(study_gresho_tiny PROPERTIES LABELS "case" PASS_REGULAR_EXPRESSION "gresho ok")
