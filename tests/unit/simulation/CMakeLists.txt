shizuku_test(test_simulation SOURCES EtaEstimateTest.cpp PointInterpolationTest.cpp LIBS Shizuku::simulation)
