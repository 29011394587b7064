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

# A stiff liquid at a free surface: standard SPH with tension and Y-DISPH are warned about with
# the reason at start-up, and do what the warnings say (issue #17 item 3).
add_test(NAME freeSurface_liquidDrop_formulations
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_liquidDrop.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/tutorial-runs/liquidDrop)
set_tests_properties(freeSurface_liquidDrop_formulations PROPERTIES LABELS case PASS_REGULAR_EXPRESSION "liquidDrop ok")
