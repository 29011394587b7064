shizuku_test(test_simulation_functions
  SOURCES PointInterpolationTest.cpp
  LIBS Shizuku::simulation)
