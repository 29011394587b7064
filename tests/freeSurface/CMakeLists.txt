# Free surfaces: wall particles (sphInit's boxWalls, the walls effect), density diffusion, and
# short runs of the freeSurface tutorials at test resolution.
shizuku_test(test_freeSurface
  SOURCES WallGenerationTest.cpp StillTankTest.cpp DensityDiffusionTest.cpp HydrostaticColumnTest.cpp LaminarViscosityTest.cpp
          ProbesTest.cpp ReconciliationColumnTest.cpp
  LIBS Shizuku::simulation Shizuku::init
  LABELS case)
target_include_directories(test_freeSurface PRIVATE ${PROJECT_SOURCE_DIR}/tests/cases)

# The 3D dam break tutorial's quick mode from a copy under another name, checked on its probes.
add_test(NAME tutorial_damBreak3D_quick
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_damBreak3D.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tutorial-runs)
set_tests_properties(tutorial_damBreak3D_quick PROPERTIES LABELS "case;tutorial" PASS_REGULAR_EXPRESSION "damBreak3D ok")
