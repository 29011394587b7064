# Free surfaces: wall particles (sphInit's boxWalls, the walls effect), density diffusion, and
# short runs of the freeSurface tutorials at test resolution.
shizuku_test(test_freeSurface
  SOURCES WallGenerationTest.cpp StillTankTest.cpp DensityDiffusionTest.cpp HydrostaticColumnTest.cpp LaminarViscosityTest.cpp
          ReconciliationColumnTest.cpp
  LIBS Shizuku::simulation Shizuku::init
  LABELS case)
target_include_directories(test_freeSurface PRIVATE ${PROJECT_SOURCE_DIR}/tests/cases)
